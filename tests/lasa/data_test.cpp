// Loading a shape (mm → SI), subsampling, and bad input naming the field.
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "lasa/lasa_config.hpp"
#include "lasa/shape_data.hpp"

namespace {

std::string temp_file(const std::string& name, const std::string& contents) {
  const std::string path =
      ::testing::TempDir() + "ilosa_lasa_" + std::to_string(::getpid()) + "_" + name;
  ilosa::write_file_atomically(path, contents);
  return path;
}

// Expects InvalidInput whose message contains `needle`.
template <typename F>
void expect_invalid(F f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no InvalidInput (expected one naming '" << needle << "')";
  } catch (const ilosa::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

const char* kTwoDemos =
    "demo,t,x,y,vx,vy\n"
    "0,0.0,12.5,-4,250,-1000\n"
    "0,0.5,2.5,1,0,0\n"
    "0,1.0,0,0,0,0\n"
    "1,0.0,-8,6,3,4\n"
    "1,0.25,0,0,0,0\n";

TEST(LasaData, ConvertsMillimetresToSi) {
  const auto shape = ilosa::lasa::load_shape(temp_file("two.csv", kTwoDemos), 1e-3);
  ASSERT_EQ(shape.demos.size(), 2u);
  EXPECT_EQ(shape.name.find("two"), shape.name.size() - 3);
  const auto& d = shape.demos[0];
  ASSERT_EQ(d.t.size(), 3);
  EXPECT_DOUBLE_EQ(d.position(0, 0), 0.0125);
  EXPECT_DOUBLE_EQ(d.position(0, 1), -0.004);
  EXPECT_DOUBLE_EQ(d.velocity(0, 0), 0.25);
  EXPECT_DOUBLE_EQ(d.velocity(0, 1), -1.0);
  EXPECT_DOUBLE_EQ(d.t(1), 0.5);  // times are seconds already
  EXPECT_DOUBLE_EQ(d.time_step(), 0.5);
  EXPECT_DOUBLE_EQ(d.duration(), 1.0);
  EXPECT_DOUBLE_EQ(shape.demos[1].position(0, 0), -0.008);
}

TEST(LasaData, SubsamplesEachDemonstration) {
  const auto shape = ilosa::lasa::load_shape(temp_file("sub.csv", kTwoDemos), 1e-3);
  const auto set = ilosa::lasa::subsample(shape, 1, 2);  // demo 0: sample 1; demo 1: sample 1
  ASSERT_EQ(set.X.rows(), 2);
  EXPECT_DOUBLE_EQ(set.X(0, 0), 0.0025);
  EXPECT_DOUBLE_EQ(set.X(1, 0), 0.0);
  const auto all = ilosa::lasa::subsample(shape, 0, 1);
  EXPECT_EQ(all.X.rows(), 5);
  EXPECT_DOUBLE_EQ(all.Y(3, 1), 0.004);
  expect_invalid([&] { ilosa::lasa::subsample(shape, 3, 1); }, "first_sample");
  expect_invalid([&] { ilosa::lasa::subsample(shape, 0, 0); }, "every");
}

TEST(LasaData, TheDevelopmentShapesHaveTheAuthorsSubsampling) {
  const auto shape =
      ilosa::lasa::load_shape(std::string(ILOSA_SOURCE_DIR) + "/data/lasa/Angle.csv", 1e-3);
  ASSERT_EQ(shape.demos.size(), 7u);
  EXPECT_EQ(shape.demos[0].t.size(), 1000);
  EXPECT_EQ(ilosa::lasa::subsample(shape, 100, 10).X.rows(), 7 * 90);
  // Every demonstration ends at the goal, the origin.
  for (const auto& d : shape.demos) EXPECT_LT(d.position.bottomRows(1).norm(), 1e-9);
}

TEST(LasaData, BadInputNamesTheField) {
  expect_invalid(
      [] { ilosa::lasa::load_shape(temp_file("novy.csv", "demo,t,x,y,vx\n0,0,1,1,1\n"), 1e-3); },
      "vy");
  expect_invalid(
      [] {
        ilosa::lasa::load_shape(
            temp_file("order.csv", "demo,t,x,y,vx,vy\n0,0,1,1,1,1\n0,1,0,0,0,0\n2,0,1,1,1,1\n"),
            1e-3);
      },
      "'demo' is 2");
  expect_invalid(
      [] {
        ilosa::lasa::load_shape(
            temp_file("time.csv", "demo,t,x,y,vx,vy\n0,0,1,1,1,1\n0,0,0,0,0,0\n"), 1e-3);
      },
      "'t'");
  expect_invalid(
      [] {
        ilosa::lasa::load_shape(temp_file("one.csv", "demo,t,x,y,vx,vy\n0,0,1,1,1,1\n"), 1e-3);
      },
      "at least 2");
  expect_invalid([] { ilosa::lasa::load_shape(temp_file("u.csv", kTwoDemos), 0); }, "unit_m");
}

TEST(LasaConfig, ReadsYamlAndNamesBadKeys) {
  const auto config = ilosa::lasa::read_lasa_config(temp_file(
      "ok.yaml", "every: 20\nkernel: const*rbf(ard)+white\nuncertainty_modulation: true\n"));
  EXPECT_EQ(config.every, 20);
  EXPECT_EQ(config.first_sample, 100);
  EXPECT_EQ(config.kernel, "const*rbf(ard)+white");
  EXPECT_TRUE(config.uncertainty_modulation);
  expect_invalid([] { ilosa::lasa::read_lasa_config(temp_file("k.yaml", "evry: 20\n")); }, "evry");
  expect_invalid([] { ilosa::lasa::read_lasa_config(temp_file("t.yaml", "restarts: many\n")); },
                 "restarts");
  expect_invalid([] { ilosa::lasa::read_lasa_config(temp_file("v.yaml", "every: 0\n")); }, "every");
  expect_invalid([] { ilosa::lasa::read_lasa_config(temp_file("s.yaml", "stabilizer: magic\n")); },
                 "magic");
}

TEST(LasaConfig, AKeyThatIsAListOrMappingIsAnError) {
  // Such a key escaped as yaml-cpp's own exception (exit 1) before it was refused.
  expect_invalid([] { ilosa::lasa::read_lasa_config(temp_file("m.yaml", "[every]: 20\n")); },
                 "a key must be a field name");
  expect_invalid(
      [] { ilosa::lasa::read_lasa_config(temp_file("n.yaml", "every: 20\n{a: 1}: 2\n")); },
      "line 2");
}

}  // namespace
