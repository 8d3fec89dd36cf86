ilosa_add_test(common_test SOURCES csv_table_test.cpp sha256_test.cpp atomic_file_test.cpp
  config_text_test.cpp copyable_unique_ptr_test.cpp DEPS ilosa::common)
