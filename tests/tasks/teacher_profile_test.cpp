// Teacher profiles: named ones are valid and ordered by skill; sampled users are distinct and
// reproducible.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "common/errors.hpp"
#include "tasks/teacher_profile.hpp"

namespace ilosa::tasks {
namespace {

TEST(TeacherProfile, NamedProfilesAreValidAndTheExpertIsQuickerAndSteadier) {
  for (const std::string& name : teacher_profile_names()) {
    EXPECT_NO_THROW(teacher_profile(name).validate()) << name;
  }
  EXPECT_NO_THROW(TeacherProfile{}.validate());
  const TeacherProfile expert = teacher_profile("expert");
  const TeacherProfile novice = teacher_profile("novice");
  EXPECT_LT(expert.reaction_delay_s, novice.reaction_delay_s);
  EXPECT_LT(expert.input_noise, novice.input_noise);
  EXPECT_LT(expert.patience_s, novice.patience_s);
}

TEST(TeacherProfile, AnUnknownNameListsTheKnownOnes) {
  EXPECT_THAT(
      [] { teacher_profile("guru"); },
      ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr(
          "unknown teacher profile 'guru'; known: " + join_names(teacher_profile_names()))));
}

TEST(TeacherProfile, ValidationNamesTheField) {
  TeacherProfile p;
  p.dead_band = 1.5;
  EXPECT_THAT([&] { p.validate(); }, ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr(
                                         "dead_band must be in [0, 0.5], got 1.5")));
}

TEST(TeacherProfile, FifteenSampledUsersAreDistinctValidAndReproducible) {
  std::set<double> delays;
  for (int i = 0; i < 15; ++i) {
    const TeacherProfile user = sample_user(i, 7);
    EXPECT_NO_THROW(user.validate());
    EXPECT_EQ(user.name, "user-" + std::to_string(i));
    delays.insert(user.reaction_delay_s);
    EXPECT_EQ(sample_user(i, 7).input_noise, user.input_noise);
  }
  EXPECT_EQ(delays.size(), 15u);
  EXPECT_NE(sample_user(0, 7).reaction_delay_s, sample_user(0, 8).reaction_delay_s);
  EXPECT_THROW(sample_user(-1, 7), InvalidInput);
}

}  // namespace
}  // namespace ilosa::tasks
