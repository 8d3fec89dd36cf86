// Every name a config or the command line gives is checked against its registry when the config
// is read: a misspelt name is an InvalidInput naming the field, the value and the known names
// (read from the registry, so that adding an entry breaks no test), before anything runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "common/errors.hpp"
#include "common/registry.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/yaml_json.hpp"
#include "gp/regressor_registry.hpp"
#include "hyperopt/registry.hpp"
#include "kernels/kernel_registry.hpp"
#include "lasa/lasa_config.hpp"
#include "learners/config_io.hpp"
#include "learners/impedance_shaping.hpp"
#include "learners/learner_config.hpp"
#include "learners/stabilizer.hpp"
#include "learners/update_rule.hpp"
#include "tasks/task_registry.hpp"
#include "tasks/teacher_profile.hpp"

namespace ilosa {
namespace {

using ::testing::HasSubstr;

template <typename Parse>
std::string error_of(Parse parse) {
  try {
    parse();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

std::string learner_error(const std::string& key, const std::string& value) {
  return error_of([&] { learners::config_from_json({{key, value}}); });
}

TEST(NamesAtTheEdge, LearnerConfigChecksEveryNameAgainstItsRegistry) {
  struct Case {
    const char* field;
    std::vector<std::string> known;
  };
  auto optimizers = hyperopt::optimizer_names();
  optimizers.insert(optimizers.begin(), learners::kNoOptimizer);
  for (const Case& c : {Case{"update_rule", learners::update_rule_names()},
                        Case{"stabilizer", learners::stabilizer_names()},
                        Case{"force_split", learners::force_split_names()},
                        Case{"regressor", gp::regressor_names()}, Case{"optimizer", optimizers}}) {
    SCOPED_TRACE(c.field);
    const std::string message = learner_error(c.field, "pseudo-inversee");
    EXPECT_THAT(message, HasSubstr(std::string(c.field) + " must be one of " + join_names(c.known) +
                                   ", got 'pseudo-inversee'"));
  }
  for (const std::string& name : learners::update_rule_names())
    EXPECT_EQ(learner_error("update_rule", name), "") << name;
  for (const std::string& name : learners::stabilizer_names())
    EXPECT_EQ(learner_error("stabilizer", name), "") << name;
}

TEST(NamesAtTheEdge, LearnerKernelSpecsAreParsedWhenTheConfigIsRead) {
  for (const char* field : {"attractor_kernel", "nullspace_kernel"}) {
    SCOPED_TRACE(field);
    const std::string message = learner_error(field, "const*rfb+white");
    EXPECT_THAT(message, HasSubstr(std::string(field) + " is not a kernel spec"));
    EXPECT_THAT(message, HasSubstr("unknown kernel 'rfb'"));
    for (const std::string& name : kernels::kernel_names()) EXPECT_THAT(message, HasSubstr(name));
  }
  EXPECT_THAT(learner_error("attractor_kernel", "rbf(length_scale=-1)"),
              HasSubstr("attractor_kernel is not a kernel spec"));
}

TEST(NamesAtTheEdge, ExperimentConfigNamesTheFieldPathBeforeAnyRun) {
  auto parse = [](const std::string& yaml) {
    return error_of(
        [&] { experiments::parse_experiment(experiments::parse_yaml(yaml, "t.yaml"), "t.yaml"); });
  };
  const std::string base = "name: t\ntask: {name: unplug}\n";
  EXPECT_THAT(parse(base + "learner: {update_rule: pseudo-inversee}\n"),
              HasSubstr("learner.update_rule: must be one of " +
                        join_names(learners::update_rule_names()) + ", got 'pseudo-inversee'"));
  EXPECT_THAT(parse(base + "learner: {optimizer: lbfgs}\n"),
              HasSubstr("learner.optimizer: must be one of"));
  EXPECT_THAT(parse(base + "learner: {attractor_kernel: matern42}\n"),
              HasSubstr("learner.attractor_kernel: is not a kernel spec"));
  EXPECT_THAT(parse(base + "variants: {off: {learner: {stabilizer: varaince-gradient}}}\n"),
              HasSubstr("variants.off.learner.stabilizer: must be one of"));
  EXPECT_THAT(
      parse(base + "evaluation: {stabilizer: varaince-gradient}\n"),
      HasSubstr("evaluation.stabilizer: unknown " + learners::stabilizer_registry().kind() +
                " 'varaince-gradient'; known: " + join_names(learners::stabilizer_names())));
  EXPECT_THAT(parse(base + "evaluation: {stabilizer: 3}\n"),
              HasSubstr("evaluation.stabilizer: must be a stabiliser name, got 3"));
  EXPECT_THAT(parse(base + "sweep: {learner.update_rule: [aggregate, agregate]}\n"),
              HasSubstr("sweep.learner.update_rule[1].learner.update_rule: must be one of"));
  EXPECT_THAT(parse(base + "learner: {preset: referense}\n"),
              HasSubstr("learner.preset: unknown learner preset 'referense'; known: " +
                        join_names(learners::learner_preset_registry().names())));
  EXPECT_THAT(parse("name: t\ntask: {name: unplugg}\n"),
              HasSubstr("task: unknown task 'unplugg'; known: " + join_names(tasks::task_names())));
  EXPECT_THAT(parse(base + "teacher: {profile: expret}\n"),
              HasSubstr("teacher.profile: unknown teacher profile 'expret'; known: " +
                        join_names(tasks::teacher_profile_names())));
}

TEST(NamesAtTheEdge, LasaConfigChecksItsNames) {
  auto parse = [](const std::string& yaml) {
    return error_of([&] { lasa::parse_lasa_config(yaml, "l.yaml"); });
  };
  EXPECT_THAT(parse("regressor: sparse-vfee\n"),
              HasSubstr("regressor must be one of " + join_names(gp::regressor_names()) +
                        ", got 'sparse-vfee'"));
  EXPECT_THAT(parse("optimizer: lbfgs\n"),
              HasSubstr("optimizer must be one of " + join_names(hyperopt::optimizer_names())));
  EXPECT_THAT(parse("stabilizer: variance\n"),
              HasSubstr("stabilizer must be one of " + join_names(learners::stabilizer_names())));
  EXPECT_THAT(parse("kernel: const*matern33+white\n"), HasSubstr("kernel is not a kernel spec"));
  EXPECT_EQ(parse("regressor: sparse-vfe\noptimizer: ceres-lbfgs\n"), "");
  EXPECT_EQ(parse("kernel: \xff\n"),
            "lasa config l.yaml: line 1 column 9: byte 0xff is not UTF-8 (save the file as UTF-8)");
}

}  // namespace
}  // namespace ilosa
