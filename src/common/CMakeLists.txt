find_package(OpenSSL REQUIRED COMPONENTS Crypto)
ilosa_add_library(common
  SOURCES csv_table.cpp atomic_file.cpp config_text.cpp sha256.cpp
  PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPS OpenSSL::Crypto)
