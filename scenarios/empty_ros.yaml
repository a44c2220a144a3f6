# The empty-world experiment (empty.yaml) on the ros backend: Robo0 and Robo1 are ROS robots, each
# driven through its move_base action server (/Robo0/move_base, /Robo1/move_base), its pose read
# from /<robot>/odom and its battery from /<robot>/battery. Real time only:
#   hemuro run scenarios/empty_ros.yaml --realtime
# (docs/ros.md: running hemuro against ROS robots).
extends: empty.yaml
name: empty_ros
world:
  kind: empty
  backend: ros
