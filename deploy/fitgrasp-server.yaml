# fitgrasp-server's shipped default configuration (docs/service.md).
#   fitgrasp-server --config deploy/fitgrasp-server.yaml [--listen HOST:PORT]
# Every key is optional: a missing key takes the value shown here. Unknown keys are errors.
# Units: SI (seconds carry _s, milliseconds _ms, bytes _bytes).

# gRPC address. Loopback by default; use 0.0.0.0:50051 to serve the cell network. Port 0 picks a
# free port (fitgrasp-server --port-file FILE writes the one it got).
listen: 127.0.0.1:50051

metrics:
  # Prometheus text endpoint (/metrics). Loopback by default; empty = off.
  listen: 127.0.0.1:9464

pool:
  # Plans that run at once, each on its own plan thread.
  concurrent_plans: 2
  # Plans that may wait for a plan thread; one more is refused at once with RESOURCE_EXHAUSTED
  # (never an unbounded backlog). RegisterGripper calls share this queue.
  queue_depth: 8
  # Threads shared by the ISF runs of all plans; 0 = one per core.
  isf_threads: 0

limits:
  # Largest cloud accepted (INVALID_ARGUMENT beyond). 2 M points: a 1.3 MP sensor with headroom.
  max_cloud_points: 2000000
  # gRPC receive limit: must hold max_cloud_points x 12 bytes (xyz) + 64 KiB; x 24 with normals.
  # 64 MiB holds 2 M points with normals plus the rest of the request.
  max_receive_message_bytes: 67108864
  # Largest PlanRequest.max_grasps, overrides.max_isf_runs and overrides.time_budget_s.
  max_grasps: 1000
  max_isf_runs: 100000
  max_time_budget_s: 30
  # Grippers RegisterGripper may add (held in memory until the server stops).
  max_registered_grippers: 32
  # Most grippers in one PlanRequest.tool_set. They plan one after another on one plan thread,
  # each with its own time budget.
  max_tool_set: 10

planner:
  # Used when a request does not set them. The other planner settings are the planner's own
  # defaults (core/planning/grasp_planner.h), which a request may override within the limits.
  max_grasps: 10
  max_isf_runs: 200
  time_budget_s: 2.0
  seed: 1
  # baseline | rcnn | auto (auto = rcnn when a detector is loaded, else baseline).
  explorer: auto

grippers:
  # One sub-folder per gripper with its gripper.yaml and meshes. A relative path is looked up
  # beside this file first, then among the bundled data ($FITGRASP_DATA_DIR, the source tree,
  # /usr/share/fitgrasp). Empty = none (register them by RPC).
  folder: grippers
  # Gripper of requests that name none; empty = the only one, when exactly one is loaded.
  default: default

detector:
  # The learned explorer's detector model. This build has no detector: keep it empty.
  model: ""

keepalive:
  # The server pings idle connections every time_ms and drops those that do not answer within
  # timeout_ms (a vanished client cannot stall a stream for long).
  time_ms: 30000
  timeout_ms: 10000
  # Client pings closer together than this count as strikes; max_ping_strikes strikes end the
  # connection with GOAWAY too_many_pings. The fitgrasp client pings every 20 s.
  min_client_ping_interval_ms: 10000
  max_ping_strikes: 2
  # Connections are closed after this age so that clients reconnect and re-resolve (load
  # balancing); calls get max_connection_age_grace_ms (>= the longest plan) to end. 0 = never.
  max_connection_age_ms: 600000
  max_connection_age_grace_ms: 60000

drain:
  # SIGTERM: health NOT_SERVING, wait health_grace_s (probes and load balancers notice), stop
  # accepting calls and give those in flight timeout_s (then they are cancelled), exit 0.
  # Kubernetes: terminationGracePeriodSeconds >= health_grace_s + timeout_s + a margin.
  health_grace_s: 1.0
  timeout_s: 30

logging:
  # trace | debug | info | warn | error | critical | off (spdlog, to stderr, with request ids).
  level: info
