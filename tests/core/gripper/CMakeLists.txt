# Unit tests of fitgrasp_gripper (and of DataPath, which locates the bundled grippers).
fitgrasp_add_test(data_path_test DEPS fitgrasp_common)
fitgrasp_add_test(gripper_model_test DEPS fitgrasp_gripper)
fitgrasp_add_test(gripper_yaml_errors_test DEPS fitgrasp_gripper)
fitgrasp_add_test(gripper_yaml_test DEPS fitgrasp_gripper)
