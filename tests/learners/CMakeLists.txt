ilosa_add_test(learners_test
  SOURCES config_test.cpp components_test.cpp learner_test.cpp model_file_test.cpp
  DEPS ilosa::learners)
ilosa_add_test(learners_replay_test SOURCES reference_replay_test.cpp DEPS ilosa::learners)
