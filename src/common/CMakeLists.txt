find_package(OpenSSL REQUIRED COMPONENTS Crypto)
ilosa_add_library(common
  SOURCES csv_table.cpp atomic_file.cpp sha256.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS OpenSSL::Crypto)
