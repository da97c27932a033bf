#include "harness/io/csv_reader.h"

#include <gtest/gtest.h>

#include <cmath>

namespace salsa::harness {
namespace {

TEST(CsvReader, ReadsBackExactNumbersNanAndBoundedIntegers) {
  const CsvTable t = CsvTable::Parse("a,b,c\n1,0.1,nan\n-7,1e-300,inf\n", "a,b,c");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.columns(), 3u);
  EXPECT_EQ(t.Int(0, 0, -10, 10), 1);
  EXPECT_EQ(t.Double(0, 1), 0.1);
  EXPECT_TRUE(std::isnan(t.Double(0, 2)));
  EXPECT_EQ(t.Double(1, 1), 1e-300);
  EXPECT_TRUE(std::isinf(t.Double(1, 2)));
  EXPECT_EQ(t.Line(1), 3);
  EXPECT_THROW(t.Int(1, 0, 0, 10), CsvFormatError);  // -7 outside [0, 10]
  EXPECT_THROW(t.Int(0, 1, 0, 10), CsvFormatError);  // 0.1 not an integer
}

TEST(CsvReader, RefusesAnotherHeaderFieldCountTruncationAndJunk) {
  EXPECT_THROW(CsvTable::Parse("", "a,b"), CsvFormatError);
  EXPECT_THROW(CsvTable::Parse("a,c\n1,2\n", "a,b"), CsvFormatError);
  EXPECT_THROW(CsvTable::Parse("a,b\n1\n", "a,b"), CsvFormatError);
  EXPECT_THROW(CsvTable::Parse("a,b\n1,2,3\n", "a,b"), CsvFormatError);
  EXPECT_THROW(CsvTable::Parse("a,b\n1,2", "a,b"), CsvFormatError);  // no final line break
  const CsvTable t = CsvTable::Parse("a,b\n1x,\n", "a,b");
  EXPECT_THROW(t.Double(0, 0), CsvFormatError);
  EXPECT_THROW(t.Double(0, 1), CsvFormatError);  // empty
  try {
    t.Double(0, 0);
  } catch (const CsvFormatError& e) {
    EXPECT_STREQ(e.what(), "line 2: a '1x' is not a number");
  }
}

}  // namespace
}  // namespace salsa::harness
