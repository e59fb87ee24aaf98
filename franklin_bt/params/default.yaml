# franklin_bt default configuration.
# Every number the simulator and the robot software use lives here, as
#   name: {value: ..., unit: ..., why: ...}
# A user config file overrides values with the same names (plain values, no unit/why):
#   robot: {radius: 0.18}
# Unknown names and values of the wrong kind are refused with the file, key and line.

robot:
  radius: {value: 0.177, unit: m, why: "Kobuki base disc (task.md)"}
  height: {value: 0.385, unit: m, why: "TurtleBot 2 with the camera plate (task.md)"}
  max_linear_speed: {value: 0.7, unit: m/s, why: "Kobuki hardware top speed (task.md)"}
  max_angular_speed: {value: 3.14159, unit: rad/s, why: "Kobuki top turn rate, 180 deg/s (task.md)"}
  max_linear_accel: {value: 1.0, unit: m/s^2, why: "TurtleBot velocity smoother default (task.md)"}
  max_angular_accel: {value: 2.0, unit: rad/s^2, why: "TurtleBot velocity smoother default (task.md)"}
  command_timeout: {value: 0.5, unit: s, why: "the Kobuki stops when no velocity command arrives for this long"}
  odometry_rate: {value: 50.0, unit: Hz, why: "Kobuki driver publishes odometry at 50 Hz"}
  bumper_arc: {value: 180.0, unit: deg, why: "Kobuki bumpers cover the front half of the disc; contacts behind press nothing"}
  bumper_centre_arc: {value: 60.0, unit: deg, why: "the centre bumper covers +-30 deg around the heading"}

camera:
  mount_x: {value: 0.05, unit: m, why: "D435 sits a little ahead of the base centre on the TurtleBot plate"}
  mount_y: {value: 0.0, unit: m, why: "camera is on the robot's centre line"}
  mount_z: {value: 0.30, unit: m, why: "optical centre height above the floor (task.md)"}
  pitch: {value: 13.5, unit: deg, why: "camera tilted down so the near floor and the garage foot are in view (task.md)"}
  width: {value: 640, unit: px, why: "D435 colour stream used by the lab"}
  height: {value: 480, unit: px, why: "D435 colour stream used by the lab"}
  fx: {value: 615.0, unit: px, why: "fair default of the lab's D435 colour intrinsics (task.md); get_rgb_K overrides"}
  fy: {value: 615.0, unit: px, why: "square pixels on the D435: fy equals fx"}
  cx: {value: 320.0, unit: px, why: "image centre"}
  cy: {value: 240.0, unit: px, why: "image centre"}
  frame_rate: {value: 30.0, unit: Hz, why: "D435 colour and cloud streams"}

simulator:
  physics_rate: {value: 100.0, unit: Hz, why: "twice the required 50 Hz, so a 0.7 m/s robot moves 7 mm a step and contacts are resolved finely"}
  contact_tolerance: {value: 0.001, unit: m, why: "a gap this small counts as touching, so a robot stopped against a wall stays in contact"}
  contact_bisections: {value: 8, unit: count, why: "halvings of a blocked step: places the robot within 7 mm / 256 of the contact"}
  room_wall_height: {value: 0.6, unit: m, why: "grey arena walls are taller than the camera, so the robot cannot see over them up close"}
  parked_speed: {value: 0.01, unit: m/s, why: "below this the robot counts as stopped for the parked rule"}
  back_wall_tolerance: {value: 0.01, unit: m, why: "a light touch of the back wall is tolerated (task.md): the footprint may reach this far into it"}
  noise_bank_size: {value: 8, unit: frames, why: "pre-drawn depth-noise frames, cycled at random offsets: per-frame noise at the cost of a lookup"}
  light_azimuth: {value: 40.0, unit: deg, why: "direction the room light comes from; faces toward it are brightest"}
  ambient: {value: 0.72, unit: ratio, why: "share of brightness a face gets with its back to the light; real walls differ by about 25 %"}

# Paint colours in OpenCV HSV (H 0-179), mean and per-pixel texture standard deviation,
# measured on the real lab frames (shared/real-frames/colour-stats.md).
colours:
  yellow: {value: [29, 168, 206], unit: hsv, why: "garage paint, real mean H29 S168 V159; V before shading, which darkens it by about 23 % on average"}
  yellow_std: {value: [1.7, 15, 17], unit: hsv, why: "real texture of the garage paint"}
  violet: {value: [124, 128, 118], unit: hsv, why: "pillar paint, real mean H124 S128 V92, dark and close to the threshold V bound; V before shading"}
  violet_std: {value: [3.7, 14, 8.0], unit: hsv, why: "real texture of the pillar paint"}
  red: {value: [4, 220, 170], unit: hsv, why: "red cylinder, real mean H5 S220 V139, brighter core"}
  red_std: {value: [1.5, 20, 20], unit: hsv, why: "real texture of the red cylinder"}
  green: {value: [60, 150, 165], unit: hsv, why: "green cylinder, real mean H57 S118 V135"}
  green_std: {value: [3.0, 11, 10], unit: hsv, why: "real texture of the green cylinder"}
  blue: {value: [97, 190, 165], unit: hsv, why: "blue cylinder, centre of the task's blue threshold (no real frame)"}
  blue_std: {value: [1.5, 15, 12], unit: hsv, why: "as the other cylinders"}
  floor: {value: [109, 22, 123], unit: hsv, why: "grey lab floor, real mean"}
  floor_std: {value: [10, 8, 12], unit: hsv, why: "speckled floor; the real std (H30 S19 V27) includes lighting gradients across the frame"}
  room_wall: {value: [100, 12, 185], unit: hsv, why: "light grey arena walls"}
  room_wall_std: {value: [10, 5, 8], unit: hsv, why: "faint texture"}
  background: {value: [20, 30, 140], unit: hsv, why: "the lab beyond the arena: dull, unsaturated"}
  background_std: {value: [20, 15, 30], unit: hsv, why: "clutter"}
  texture_reference_jitter: {value: 4.0, unit: hsv, why: "the world format's default colour_jitter; the std values above are for this amplitude and scale with it"}

# World generator (franklin worlds generate) and its solvability check.
generator:
  grid_resolution: {value: 0.02, unit: m, why: "cell size of the solvability check: fine against 6 cm of clearance per side"}
  clearance_margin: {value: 0.005, unit: m, why: "the robot must pass with at least this gap, not just touch"}
  staging_distance: {value: 0.45, unit: m, why: "point on the garage axis in front of the entrance that a solvable world must reach"}
  room_margin: {value: 1.2, unit: m, why: "room walls stand this far beyond the robot and garage, leaving space to drive around"}
  v1_distance: {value: [0.8, 2.5], unit: m, why: "variant 1: entrance distance from the robot (issue 2)"}
  v1_facing: {value: 45.0, unit: deg, why: "variant 1: entrance faces the robot within this angle"}
  v1_image_margin: {value: 20.0, unit: px, why: "variant 1: both pillars at least this far inside the image"}
  v2_distance: {value: [0.8, 3.0], unit: m, why: "variants 2 and 3: garage centre distance from the robot"}
  v3_obstacles: {value: [2, 6], unit: count, why: "variant 3: number of obstacles"}
  obstacle_garage_gap: {value: 0.5, unit: m, why: "task.md: obstacles stand at least this far from the garage"}
  obstacle_spacing: {value: 0.5, unit: m, why: "task.md: the write-up needed obstacles this far apart"}
  obstacle_robot_gap: {value: 0.45, unit: m, why: "obstacles start clear of the robot, with room to turn in place"}
  obstacles_on_route: {value: 0.4, unit: ratio, why: "share of variant-3 obstacles placed near the straight route to the entrance"}
  route_band: {value: 0.25, unit: m, why: "half-width of the band around the straight route where route obstacles go"}
  attempts: {value: 2000, unit: count, why: "draws per world before the generator gives up and says so"}
