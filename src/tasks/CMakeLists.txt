# The paper's tasks in simulation and the scripted teacher. Knows the robot (ilosa::control),
# not the learner: the experiment runner converts recordings and inputs for it.
ilosa_add_library(tasks
  SOURCES
    task.cpp
    task_parameters.cpp
    task_registry.cpp
    start_pose.cpp
    teacher_profile.cpp
    demonstration_hand.cpp
    teacher.cpp
    unplug_task.cpp
    unplug_socket.cpp
    push_box_task.cpp
    wipe_board_contact.cpp
    wipe_board_loops.cpp
    wipe_board_task.cpp
    insert_plug_socket.cpp
    insert_plug_task.cpp
  PUBLIC_DEPS ilosa::control ilosa::common Eigen3::Eigen)
