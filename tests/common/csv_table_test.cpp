#include "common/csv_table.hpp"

#include <cstdio>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"

namespace ilosa {
namespace {

using ::testing::HasSubstr;

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    CsvTable::read(path);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, ReadsHeaderAndValues) {
  const auto table = CsvTable::read(write_temp("ok.csv", "a, b\n1,2.5\n-3,4e-2\n"));
  ASSERT_EQ(table.rows(), 2);
  EXPECT_EQ(table.header()[1], "b");
  EXPECT_DOUBLE_EQ(table.values()(1, 1), 0.04);
  EXPECT_DOUBLE_EQ(table.columns({"b", "a"})(1, 1), -3.0);
}

TEST(CsvTable, ErrorsNameTheFileLineAndColumn) {
  EXPECT_THAT(error_of("/nonexistent/x.csv"), HasSubstr("cannot read CSV file"));
  EXPECT_THAT(error_of(write_temp("empty.csv", "")), HasSubstr("empty"));
  EXPECT_THAT(error_of(write_temp("wide.csv", "a,b\n1,2,3\n")), HasSubstr("line 2: 3 cells"));
  EXPECT_THAT(error_of(write_temp("nan.csv", "a,b\n1,nan\n")),
              HasSubstr("column 'b': 'nan' is not a finite number"));
  EXPECT_THAT(error_of(write_temp("word.csv", "a,b\n1,x\n")), HasSubstr("'x'"));
}

TEST(CsvTable, UnknownColumnListsTheKnownOnes) {
  const auto table = CsvTable::read(write_temp("cols.csv", "x,y\n1,2\n"));
  try {
    table.column_index("z");
    FAIL() << "expected an error";
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown column 'z'"));
    EXPECT_THAT(e.what(), HasSubstr("x, y"));
  }
}

TEST(CsvTable, WriteThenReadRoundTrips) {
  Eigen::MatrixXd values(2, 2);
  values << 1.25, -2, 3e-7, 4;
  const std::string path = ::testing::TempDir() + "round.csv";
  CsvTable({"p", "q"}, values).write(path);
  EXPECT_TRUE(CsvTable::read(path).values().isApprox(values, 1e-12));
}

TEST(CsvTable, SkipsAUtf8ByteOrderMarkBeforeTheHeader) {
  // Saved by a spreadsheet program: the mark used to become part of the first column's name.
  const auto path = write_temp("bom.csv", "\xEF\xBB\xBFt,x\n0,1\n");
  const auto table = CsvTable::read(path);
  EXPECT_EQ(table.column_index("t"), 0);
  EXPECT_EQ(table.values()(0, 1), 1.0);
}

TEST(CsvTable, AFileOfOnlyAByteOrderMarkIsEmpty) {
  // Found by csv_table_fuzzer: the header was empty once the mark was removed, and the row
  // count divided by its zero width.
  EXPECT_THAT(error_of(write_temp("only_bom.csv", "\xEF\xBB\xBF")), HasSubstr("is empty"));
  EXPECT_THAT(error_of(write_temp("bom_blank.csv", "\xEF\xBB\xBF \t\n1,2\n")),
              HasSubstr("is empty"));
}

TEST(CsvTable, RefusesARepeatedColumnName) {
  EXPECT_THAT(error_of(write_temp("repeat.csv", "t,x,x\n0,1,2\n")),
              HasSubstr("header column 3 repeats the name 'x' of column 2"));
}

TEST(SplitList, RejectsEmptyItems) {
  EXPECT_EQ(split_list("x, y,z", "--inputs").size(), 3u);
  EXPECT_THROW(split_list("x,,z", "--inputs"), InvalidInput);
}

}  // namespace
}  // namespace ilosa
