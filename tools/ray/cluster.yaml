# A Ray cluster of your own machines for `gait optimize --ray`: `ray up tools/ray/cluster.yaml`,
# then on the head `target/release/gait optimize RECIPE --ray auto` (or from here with
# `ray attach`). Workers need Python with Ray only: the search ships `gait`, the FMUs and the
# installation's scenarios and parameter sets with the job. Fill in the hosts and the user.
cluster_name: gait
provider:
  type: local
  head_ip: head.example.org
  worker_ips: [worker1.example.org, worker2.example.org]
auth:
  ssh_user: gait
min_workers: 2
max_workers: 2
setup_commands:
  - python3 -m venv ~/gait-ray && ~/gait-ray/bin/pip install -q "ray==2.40.0"
head_start_ray_commands:
  - ~/gait-ray/bin/ray stop
  - ~/gait-ray/bin/ray start --head --port=6379 --autoscaling-config=~/ray_bootstrap_config.yaml
worker_start_ray_commands:
  - ~/gait-ray/bin/ray stop
  - ~/gait-ray/bin/ray start --address=$RAY_HEAD_IP:6379
