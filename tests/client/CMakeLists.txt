# Client tests: option checks offline, then the client (and `fitgrasp plan --server`) against the
# real fitgrasp-server binary on 127.0.0.1 with an ephemeral port.
fitgrasp_add_test(grasp_client_test DEPS fitgrasp_client fitgrasp_server_testing fitgrasp_geometry
  nlohmann_json::nlohmann_json LABELS integration TIMEOUT 600)
