#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "session/recording.hpp"
#include "session/teaching_session.hpp"
#include "session_test_support.hpp"

namespace ilosa::session {
namespace {

using testing::advance;
using testing::model_text;

std::string refusal(TeachingSession& session, const SessionInput& in) {
  try {
    session.input(in);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

SessionInput command(SessionCommand c) { return SessionInput::make_command(c); }

// A whole teaching session on the unplug task, as a person would give it: pull the plug out by
// hand, train, correct the run with the 3-D mouse, label the goal.
void teach(TeachingSession& s) {
  advance(s, 5);
  s.input(command(SessionCommand::kDemonstrate));
  s.input(SessionInput::hand_force({0, 0, 40}));
  advance(s, 60);
  s.input(SessionInput::hand_force({0, 0, 0}));
  advance(s, 120);
  s.input(command(SessionCommand::kStop));
  advance(s, 2);
  s.input(command(SessionCommand::kTrain));
  s.input(command(SessionCommand::kReset));
  advance(s, 3);
  s.input(command(SessionCommand::kRun));
  advance(s, 30);
  s.input(SessionInput::teleop({0.6, 0, -0.3}));
  advance(s, 15);
  s.input(SessionInput::teleop({0, 0, 0}));
  advance(s, 40);
  s.input(SessionInput::goal());
  advance(s, 10);
  s.input(command(SessionCommand::kStop));
  advance(s, 1);
  s.finish_log();
}

// A front end finds the scene to draw through the session's world, which only a simulated
// robot has: it is the session's own robot, and an external robot's session has no world.
TEST(TeachingSession, ASimulatedSessionsWorldIsItsRobotAndAnExternalOneHasNone) {
  SessionSetup setup;
  auto simulated = make_simulated_session(setup);
  ASSERT_NE(simulated->world(), nullptr);
  EXPECT_EQ(static_cast<const control::Robot*>(&simulated->world()->simulation()),
            simulated->robot());
  EXPECT_EQ(make_external_session(setup)->world(), nullptr);
}

TEST(TeachingSession, RefusesCommandsThePhaseDoesNotAllowAndLogsNothing) {
  SessionSetup setup;
  auto s = make_simulated_session(setup);
  EXPECT_EQ(s->phase(), Phase::kIdle);
  EXPECT_NE(refusal(*s, command(SessionCommand::kTrain)).find("demonstration"), std::string::npos);
  EXPECT_NE(refusal(*s, command(SessionCommand::kRun)).find("train"), std::string::npos);
  EXPECT_NE(refusal(*s, SessionInput::goal()).find("goal"), std::string::npos);
  EXPECT_NE(refusal(*s, command(SessionCommand::kStop)).find("nothing to stop"), std::string::npos);
  EXPECT_NE(refusal(*s, SessionInput::make_command(SessionCommand::kSave, "m.json")).find("model"),
            std::string::npos);
  EXPECT_NE(refusal(*s, command(SessionCommand::kUndoLastRound)).find("undo"), std::string::npos);
  EXPECT_NE(refusal(*s, SessionInput::teleop({2, 0, 0})).find("teleop"), std::string::npos);
  EXPECT_TRUE(s->log().records().empty());
  EXPECT_EQ(s->phase(), Phase::kIdle);
}

TEST(TeachingSession, KinestheticDemonstrationTrainRunAndReplayBitForBit) {
  SessionSetup setup;
  auto live = make_simulated_session(setup);
  const Eigen::Vector3d start = live->view().robot.p_WE_m;
  teach(*live);
  ASSERT_EQ(live->demonstrations().size(), 1u);
  const auto& demo = live->demonstrations().front();
  // 1.8 s at 10 Hz, and the hand pulled the TCP up.
  EXPECT_EQ(demo.time_s.size(), 18);
  EXPECT_GT(demo.positions_m(demo.positions_m.rows() - 1, 2) - start.z(), 0.03);
  ASSERT_NE(live->learner(), nullptr);
  EXPECT_GT(live->learner()->counters().feedback_steps, 10);
  EXPECT_EQ(live->learner()->counters().goal_labels, 1);
  EXPECT_EQ(live->phase(), Phase::kTrained);
  EXPECT_EQ(live->view().rounds, 1);

  // The log through a fresh session: the same model, bit for bit.
  const std::string dir = testing::temp_path("recording");
  write_recording_setup(dir, setup);
  write_recording_state(dir, *live);
  auto replayed = replay_recording(dir);
  EXPECT_EQ(replayed->tick(), live->tick());
  EXPECT_EQ(model_text(*replayed), model_text(*live));
  // The recording's model file is the bytes the replay's model saves to.
  learners::save_model(*replayed->learner(), dir + "/replayed.json");
  EXPECT_EQ(read_file(dir + "/replayed.json"), read_file(dir + "/model.json"));
  std::filesystem::remove_all(dir);

  // The replay is sensitive to when an input came: the correction one tick later is another
  // model (so the equality above is not vacuous).
  EventLog shifted;
  for (const auto& r : live->log().records()) {
    if (r.type == EventRecord::Type::kInput && r.input.kind == InputKind::kTeleop &&
        !r.input.value.isZero())
      shifted.add_input(r.tick + 1, r.time_s, r.input);
    else if (r.type == EventRecord::Type::kEnd)
      shifted.add_end(r.tick, r.time_s);
    else
      shifted.add_input(r.tick, r.time_s, r.input);
  }
  auto other = make_simulated_session(setup, false);
  replay_log(*other, shifted);
  EXPECT_NE(model_text(*other), model_text(*live));
}

TEST(TeachingSession, UndoLastRoundRestoresTheModelOfTheRoundsStart) {
  SessionSetup setup;
  auto s = make_simulated_session(setup);
  s->input(command(SessionCommand::kDemonstrate));
  s->input(SessionInput::hand_force({0, 0, 45}));
  advance(*s, 100);
  s->input(SessionInput::hand_force({0, 0, 0}));
  s->input(command(SessionCommand::kStop));
  s->input(command(SessionCommand::kTrain));
  const learners::LearnerState trained = s->learner()->state();
  s->input(command(SessionCommand::kReset));
  s->input(command(SessionCommand::kRun));
  s->input(SessionInput::teleop({0, 0.8, 0}));
  advance(*s, 20);
  EXPECT_NE(s->learner()->state().attractor_targets_m, trained.attractor_targets_m);
  s->input(command(SessionCommand::kPause));
  EXPECT_EQ(s->phase(), Phase::kPaused);
  const long feedback = s->learner()->counters().feedback_steps;
  advance(*s, 10);  // paused: the held teleop input is not feedback
  EXPECT_EQ(s->learner()->counters().feedback_steps, feedback);
  s->input(command(SessionCommand::kUndoLastRound));
  EXPECT_EQ(s->phase(), Phase::kTrained);
  // The databases exactly (the kernel is refitted from its saved θ).
  const learners::LearnerState undone = s->learner()->state();
  EXPECT_EQ(undone.positions_m, trained.positions_m);
  EXPECT_EQ(undone.attractor_targets_m, trained.attractor_targets_m);
  EXPECT_EQ(undone.stiffness_targets, trained.stiffness_targets);
  EXPECT_EQ(undone.counters.feedback_steps, trained.counters.feedback_steps);
  EXPECT_NE(refusal(*s, command(SessionCommand::kUndoLastRound)).find("no run"), std::string::npos);
}

TEST(TeachingSession, SaveWritesTheModelAtomicallyAndAFailedSaveIsNotLogged) {
  SessionSetup setup;
  auto s = make_simulated_session(setup);
  s->input(command(SessionCommand::kDemonstrate));
  s->input(SessionInput::hand_force({0, 0, 45}));
  advance(*s, 60);
  s->input(command(SessionCommand::kStop));
  s->input(command(SessionCommand::kTrain));
  const std::string path = testing::temp_path("saved.json");
  s->input(SessionInput::make_command(SessionCommand::kSave, path));
  const std::string again = testing::temp_path("saved-again.json");
  learners::save_model(*s->learner(), again);
  EXPECT_EQ(read_file(path), read_file(again));
  EXPECT_NE(learners::load_model(path), nullptr);
  std::filesystem::remove(path);
  std::filesystem::remove(again);
  const auto logged = s->log().records().size();
  EXPECT_NE(refusal(*s, SessionInput::make_command(SessionCommand::kSave,
                                                   "/nonexistent-dir/x/model.json"))
                .find("nonexistent"),
            std::string::npos);
  EXPECT_EQ(s->log().records().size(), logged);
}

TEST(TeachingSession, ResetDuringADemonstrationDiscardsItAndPutsTheRobotBack) {
  SessionSetup setup;
  auto s = make_simulated_session(setup);
  advance(*s, 2);
  const Eigen::Vector3d start = s->view().robot.p_WE_m;
  s->input(command(SessionCommand::kDemonstrate));
  EXPECT_EQ(s->phase(), Phase::kDemonstrate);
  // Up, out of the socket: sideways, the hole's wall holds the seated plug within its clearance.
  s->input(SessionInput::hand_force({0, 0, 45}));
  advance(*s, 50);
  EXPECT_EQ(s->view().output.mode, control::ControlMode::kKinesthetic);
  EXPECT_GT((s->view().robot.p_WE_m - start).norm(), 0.01);
  s->input(SessionInput::hand_force({0, 0, 0}));
  s->input(command(SessionCommand::kReset));
  advance(*s, 2);
  EXPECT_EQ(s->phase(), Phase::kIdle);
  EXPECT_TRUE(s->demonstrations().empty());
  EXPECT_LT((s->view().robot.p_WE_m - start).norm(), 0.005);
  EXPECT_EQ(s->view().output.mode, control::ControlMode::kImpedance);
}

}  // namespace
}  // namespace ilosa::session
