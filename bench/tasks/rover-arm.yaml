# After Whitman & Choset's rover arm (Sec. IV-A, Figs. 1, 3): five sample tubes on the
# ground in front of the rover, picked from above within 30 degrees of the vertical, and
# five slots in a rack on the chassis between two plates, entered horizontally; five HEBI
# joints on the chassis. Boxes for the chassis, the front wheels and the rack's plates.
format: 1
name: rover-arm
catalog: hebi-x
robot:
  modules: [X8-16, link, X8-9, link, X5-9, link, X5-4, link, X5-1, link, end-effector]
link_length: {min: 0.05, max: 0.5}
base:
  position: [0.0, 0.0, 0.0]
targets:
  - {position: [0.55, -0.30, -0.40], tip_axis: [0, 0, -1], tolerance: {position: 0.01, angle_deg: 30}}
  - {position: [0.55, -0.15, -0.40], tip_axis: [0, 0, -1], tolerance: {position: 0.01, angle_deg: 30}}
  - {position: [0.55, 0.00, -0.40], tip_axis: [0, 0, -1], tolerance: {position: 0.01, angle_deg: 30}}
  - {position: [0.55, 0.15, -0.40], tip_axis: [0, 0, -1], tolerance: {position: 0.01, angle_deg: 30}}
  - {position: [0.55, 0.30, -0.40], tip_axis: [0, 0, -1], tolerance: {position: 0.01, angle_deg: 30}}
  - {position: [-0.30, -0.20, 0.15], tip_axis: [-1, 0, 0], tolerance: {position: 0.01, angle_deg: 10}}
  - {position: [-0.30, -0.10, 0.15], tip_axis: [-1, 0, 0], tolerance: {position: 0.01, angle_deg: 10}}
  - {position: [-0.30, 0.00, 0.15], tip_axis: [-1, 0, 0], tolerance: {position: 0.01, angle_deg: 10}}
  - {position: [-0.30, 0.10, 0.15], tip_axis: [-1, 0, 0], tolerance: {position: 0.01, angle_deg: 10}}
  - {position: [-0.30, 0.20, 0.15], tip_axis: [-1, 0, 0], tolerance: {position: 0.01, angle_deg: 10}}
obstacles:
  - {type: ground, z: -0.5}
  - {type: box, center: [-0.35, 0.0, -0.3], size: [0.7, 0.6, 0.5]}      # chassis, top at z = -0.05
  - {type: box, center: [0.1, -0.42, -0.35], size: [0.3, 0.14, 0.3]}    # front wheels
  - {type: box, center: [0.1, 0.42, -0.35], size: [0.3, 0.14, 0.3]}
  - {type: box, center: [-0.45, 0.0, 0.05], size: [0.2, 0.6, 0.1]}      # rack: lower plate
  - {type: box, center: [-0.45, 0.0, 0.27], size: [0.2, 0.6, 0.1]}      # rack: upper plate
clearance: 0.01
payload: 0.05
waypoints_per_target: 3
# The slots are a narrow channel: RRTConnect needs more than the default 2,000
# iterations (and 10 s) to slide the tool from one slot to the next.
planning: {iterations_per_segment: 20000, time_per_segment: 60}
solver: {seeds: 8, time_limit: 300, rng_seed: 1}
