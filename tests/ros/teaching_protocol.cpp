#include "teaching_protocol.hpp"

#include <fstream>
#include <sstream>

#include "learners/config_io.hpp"
#include "learners/model_file.hpp"
#include "session/recording.hpp"
#include "tasks/demonstration_hand.hpp"
#include "tasks/teacher.hpp"
#include "tasks/teacher_profile.hpp"

namespace ilosa::test {

using session::SessionCommand;
using session::SessionInput;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

InProcessResult teach_in_process(const TeachingProtocol& protocol) {
  session::SessionSetup setup;
  setup.task = protocol.task;
  setup.learner = learners::read_config_file(protocol.learner_config);
  const std::unique_ptr<session::TeachingSession> s =
      session::make_simulated_session(setup, /*write_saves=*/false);
  const tasks::Task& task = *s->world()->task();
  const tasks::TeacherProfile profile = tasks::teacher_profile(protocol.profile);
  tasks::ScriptedTeacher teacher(task, profile, protocol.seed);
  const double dt = s->policy_period_s();

  s->input(SessionInput::make_command(SessionCommand::kDemonstrate));
  tasks::DemonstrationHand hand(task, profile, protocol.seed, 0, s->robot()->state());
  while (!hand.finished(s->robot()->state().time_s)) {
    const control::RobotState& state = s->robot()->state();
    hand.update(state, dt);
    s->input(SessionInput::hand_force(hand.wrench(state).head<3>()));
    s->advance();
  }
  s->input(SessionInput::hand_force(Eigen::Vector3d::Zero()));
  s->input(SessionInput::make_command(SessionCommand::kStop));
  s->input(SessionInput::make_command(SessionCommand::kTrain));

  InProcessResult result;
  const long run_ticks = std::lround(protocol.run_s / dt);
  auto run = [&](bool correct) {
    s->input(SessionInput::make_command(SessionCommand::kReset));
    s->input(SessionInput::make_command(SessionCommand::kRun));
    teacher.begin_episode();
    Eigen::Vector3d u_sent = Eigen::Vector3d::Zero();
    for (long k = 0; k < run_ticks; ++k) {
      if (correct) {
        const tasks::TeleopInput in = teacher.feedback(s->robot()->state(), task.progress());
        if (in.u != u_sent) s->input(SessionInput::teleop(in.u));
        u_sent = in.u;
        if (in.goal_pressed) {
          s->input(SessionInput::goal());
          result.goal_labels_m.push_back(s->robot()->state().p_WE_m);
        }
      }
      s->advance();
    }
    if (!u_sent.isZero()) s->input(SessionInput::teleop(Eigen::Vector3d::Zero()));
  };
  for (int round = 0; round < protocol.correction_rounds; ++round) {
    run(true);
    s->input(SessionInput::make_command(SessionCommand::kStop));
  }
  run(false);
  const tasks::TaskProgress progress = task.progress();
  result.success = progress.success;
  result.goal_error_m = progress.goal_error_m;
  const auto released = progress.metrics.find("released");
  result.released = released != progress.metrics.end() ? released->second : 0.0;
  if (s->learner() != nullptr) result.model = learners::model_to_json(*s->learner());
  return result;
}

}  // namespace ilosa::test
