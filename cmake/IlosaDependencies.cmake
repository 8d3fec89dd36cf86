# Every third-party dependency is found here, once. Each is a Debian 12 package listed in
# scripts/debian-packages.txt; third_party_notes/ says why each was chosen.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
# Dense factorisations (Cholesky and its inverse) go to LAPACK; Debian's alternatives point
# liblapack.so.3 at OpenBLAS once libopenblas-dev is installed.
set(BLA_VENDOR OpenBLAS)
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
