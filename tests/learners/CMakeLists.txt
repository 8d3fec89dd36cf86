ilosa_add_test(learners_replay_test SOURCES reference_replay_test.cpp DEPS ilosa::learners)
