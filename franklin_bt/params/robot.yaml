# The robot software's parameters: every number the trees, the skills and the lab adapter
# use lives here, as
#   name: {value: ..., unit: ..., why: ...}
# The lab robot loads this file only; the simulator and the benchmarks add simulator.yaml.
# A user config file overrides values with the same names (plain values, no unit/why):
#   robot: {radius: 0.18}
# Unknown names and values of the wrong kind are refused with the file, key and line.

robot:
  radius: {min: 0.05, max: 0.5, value: 0.177, unit: m,
      why: "the Kobuki base is a disc of this radius: every clearance is measured from it"}
  height: {min: 0.05, max: 2.0, value: 0.385, unit: m,
      why: "TurtleBot 2 with its camera plate: points above this cannot touch it"}
  max_linear_speed: {min: 0.01, max: 0.7, value: 0.7, unit: m/s,
      why: "the Kobuki's top speed: commands above it are clamped"}
  max_angular_speed: {min: 0.1, max: 3.14159, value: 3.14159, unit: rad/s,
      why: "the Kobuki's top turn rate (180 deg/s): commands above it are clamped"}
  max_linear_accel: {min: 0.05, max: 5.0, value: 1.0, unit: m/s^2,
      why: "what the TurtleBot's velocity smoother allows: faster changes make the wheels slip"}
  max_angular_accel: {min: 0.1, max: 10.0, value: 2.0, unit: rad/s^2,
      why: "what the TurtleBot's velocity smoother allows for turning"}
  command_timeout: {min: 0.05, max: 5.0, value: 0.5, unit: s,
      why: "the Kobuki stops when no velocity command arrives for this long"}
  odometry_rate: {min: 1.0, max: 1000.0, value: 50.0, unit: Hz,
      why: "Kobuki driver publishes odometry at 50 Hz"}
  bumper_arc: {value: 180.0, unit: deg,
      why: "Kobuki bumpers cover the front half of the disc; contacts behind press nothing"}
  bumper_centre_arc: {value: 60.0, unit: deg,
      why: "the centre bumper covers +-30 deg around the heading"}

camera:
  mount_x: {value: 0.05, unit: m,
      why: "D435 sits a little ahead of the base centre on the TurtleBot plate"}
  mount_y: {value: 0.0, unit: m, why: "camera is on the robot's centre line"}
  mount_z: {value: 0.30, unit: m,
      why: "height of the D435's optical centre above the floor on the TurtleBot's top plate"}
  pitch: {value: 13.5, unit: deg,
      why: "the camera is tilted down so that the floor in front and the garage's foot are in view"}
  width: {value: 640, unit: px, why: "D435 colour stream used by the lab"}
  height: {value: 480, unit: px, why: "D435 colour stream used by the lab"}
  fx: {value: 615.0, unit: px,
      why: "a fair default for the lab's D435 colour intrinsics, used until the robot's own
      get_rgb_K replaces it"}
  fy: {value: 615.0, unit: px, why: "square pixels on the D435: fy equals fx"}
  cx: {value: 320.0, unit: px,
      why: "the principal point's column, at the image centre until get_rgb_K says otherwise"}
  cy: {value: 240.0, unit: px,
      why: "the principal point's row, at the image centre until get_rgb_K says otherwise"}
  frame_rate: {min: 1.0, max: 120.0, value: 30.0, unit: Hz,
      why: "D435 capture rate, and the colour stream's: colour and depth are captured together"}
  cloud_rate: {min: 1.0, max: 120.0, value: 15.0, unit: Hz,
      why: "the registered cloud is published for every other capture: the lab laptop's realsense
      driver cannot register and serialise 307,200 points 30 times a second"}

# Perception (franklin_bt/skills/perception.py). HSV in OpenCV's scale (H 0-179); each colour is
# one or more [lower, upper] bands.
perception:
  latency_compensation: {value: true, unit: bool,
      why: "place each frame from the pose at its capture time and carry the cloud to the colour
      frame's capture; off only to measure what latency costs (franklin perf latency)"}
  carry_fill_gap: {min: 0.0, max: 0.5, value: 0.03, unit: m,
      why: "a pixel left empty by carrying the cloud, between two neighbours this close in depth,
      lies on their surface: a 5 cm cylinder's front spans less than 3 cm in depth"}
  yellow: {value: [[22, 120, 85, 35, 255, 255]], unit: hsv,
      why: "the garage paint's band: it holds 5-95 % of the real frames' yellow pixels"}
  violet: {value: [[118, 70, 65, 140, 255, 135]], unit: hsv,
      why: "the pillar paint's band; real violet sits at V 77-106, dark and close to the upper
      bound"}
  red: {value: [[0, 150, 80, 8, 255, 255], [172, 150, 80, 179, 255, 255]], unit: hsv,
      why: "red wraps round the hue circle, so it needs both ends; S and V down to the real
      cylinder's 5th percentiles"}
  green: {value: [[45, 85, 75, 80, 255, 255]], unit: hsv,
      why: "holds the real green cylinder (H 51-62, S 92-130) with room for lighting"}
  blue: {value: [[92, 114, 81, 103, 255, 255]], unit: hsv,
      why: "holds the real blue cylinder's hue, away from the violet pillars' 118 and up"}
  min_area: {value: 300, unit: px,
      why: "smaller blobs are reflections, or objects too far to place from their few cloud points"}
  shrink_width: {value: 0.7, unit: ratio,
      why: "the min-area rectangle is narrowed so the colour/cloud misregistration cannot pull in
      background points"}
  shrink_height: {value: 0.9, unit: ratio,
      why: "as shrink_width, vertically: the rectangle's top and bottom edges stay off the floor and
      the background"}
  depth_gap: {min: 0.01, max: 1.0, value: 0.08, unit: m,
      why: "cloud points of one obstacle blob this far apart in range, with none between, are two
      cylinders of one colour, one behind the other: a cylinder is 5.3 cm deep and the depth noise
      at 1.5 m about 1 cm"}
  registration_margin: {min: 0, max: 20, value: 2, unit: px,
      why: "the cloud sits up to 2 px off the colour image (simulator: world_defaults
      registration_shift): a blob's pixels this close to its edge may carry the depth of what stands
      beside or in front of it, so they are not sampled"}
  min_points: {value: 150, unit: count,
      why: "fewer valid cloud points than this make the median position jump by centimetres"}
  max_points: {value: 1200, unit: count,
      why: "larger samples are thinned evenly: the median moves by well under a millimetre, the cost
      stays bounded"}
  max_range: {value: 4.0, unit: m,
      why: "objects placed farther than this are too noisy to use (depth noise grows with range
      squared)"}
  garage_stride: {value: 3, unit: px,
      why: "every 3rd yellow pixel per row and column is projected: the garage points keep 1 cm
      detail at a ninth of the cost"}
  max_garage_pixels: {value: 4000, unit: count,
      why: "at most this many yellow pixels are projected per frame: the 1 cm cells of a 0.6 m
      garage are fewer"}
  garage_cell: {value: 0.01, unit: m,
      why: "garage points are reduced to unique cells of this size: as fine as the 1 cm map, far
      fewer points"}
  garage_outlier: {value: 0.5, unit: m,
      why: "garage points farther than this from their median belong to something else: the garage
      is 0.59 m wide"}
  violet_close: {value: 5, unit: px,
      why: "closing kernel for the violet mask: joins the 1-2 px seam between a pillar's two
      differently lit faces"}
  pillar_merge: {value: 0.12, unit: m,
      why: "two violet blobs placed closer than this are one pillar (the pillars stand 0.535 m
      apart)"}
  garage_clearance: {min: 0.0, max: 0.5, value: 0.25, unit: m,
      why: "the task's cylinders stand at least 0.5 m from the garage: an obstacle placed nearer
      than half that to the walls seen in the same view has their depth, not its own"}
  border_margin: {value: 2, unit: px,
      why: "a blob this close to the image's left or right edge is cut by it: a pillar is not
      placed, an obstacle only updates the landmark it matches"}
  object_height: {min: 0.05, max: 2.0, value: 0.35, unit: m,
      why: "the task's cylinders and the garage's pillars are this tall: without a cloud, a blob
      standing on the floor must span the rows such an object spans at its range"}
  standing_height_tolerance: {min: 0.0, max: 2.0, value: 0.35, unit: ratio,
      why: "a blob may be this share taller than an object at its range (shading, the colour's
      bleed at the edges); a person's legs, 0.85 m tall, are far more"}
  standing_min_height_share: {min: 0.0, max: 1.0, value: 0.3, unit: ratio,
      why: "a blob at least this share of an object's height at its range may be one partly
      hidden by a neighbour; a tape lying on the floor spans a few rows, far less"}
  standing_row_slack: {min: -50.0, max: 50.0, value: 2.0, unit: px,
      why: "rows of rounding at the horizon: an object standing on the floor, however far, meets
      it below the horizon by more than this"}
  standing_max_widths: {min: 1.0, max: 20.0, value: 3.0, unit: "cylinder widths",
      why: "without a cloud, a blob at most this many cylinders wide at its range may be
      cylinders of one colour side by side; a box or a table's edge is wider"}
  standing_max_bottom: {min: 0.0, max: 1.0, value: 0.1, unit: m,
      why: "with a cloud, an object's lowest points lie this close to the floor: a cylinder's
      bottom is seen within 3 cm, a chair seat 0.4 m up"}
  standing_min_top: {min: 0.0, max: 1.0, value: 0.05, unit: m,
      why: "with a cloud, an object's highest points reach this high: a tape lies 2 mm up, a
      cylinder's visible part rises 0.1 m or more"}
  standing_max_footprint: {min: 0.05, max: 2.0, value: 0.25, unit: m,
      why: "with a cloud, an obstacle's points span at most this across the line of sight: three
      cylinders' width with all noise, less than a box or a board"}
  standing_low_percentile: {min: 0.0, max: 50.0, value: 5.0, unit: "%",
      why: "the lowest points are this percentile of heights: a few stray points of the floor or
      of what stands behind do not count"}
  standing_high_percentile: {min: 50.0, max: 100.0, value: 95.0, unit: "%",
      why: "the highest points are this percentile of heights, for the same reason"}
  pillar_half_depth: {value: 0.025, unit: m,
      why: "a pillar's visible faces lie this far in front of its centre: added along the ray"}
  obstacle_radius: {value: 0.0265, unit: m,
      why: "the obstacle cylinders' radius: their visible surface lies this far in front of their
      axis"}
  max_surface_spread: {min: 0.01, max: 1.0, value: 0.08, unit: m,
      why: "the middle 90 % of an obstacle blob's points span at most this across the line of sight:
      a cylinder's face is 5.3 cm wide, plus 1 cm of depth noise and a pixel of blur on each side;
      wider is the floor or a wall behind the blob"}
  edge_bleed: {min: 0, max: 40, value: 6, unit: px,
      why: "the cloud may sit this far off the colour frame at a blob's edge: 2 px of registration,
      and up to 4 more where the cloud is carried across the start of a turn; what is beside a
      blob is read beyond it"}
  beside_rows: {min: 1, max: 100, value: 4, unit: rows,
      why: "a side of a blob is judged from at least this many rows with depth: fewer are a thin
      blob's noise"}
  beside_rows_max: {min: 1, max: 480, value: 24, unit: rows,
      why: "at most this many rows are read on each side of a blob, evenly spaced: plenty for a
      median, and cheap"}
  beside_band: {value: [0.15, 0.85], unit: ratio,
      why: "the share of a blob's height, from its top, whose rows are read beside it: clear of
      the floor below and of the top edge, as shrink_height keeps the blob's own sample"}
  beside_gap: {min: 0, max: 20, value: 2, unit: px,
      why: "what is beside a blob is read this far past the misregistration (edge_bleed): clear
      of the blurred edge"}
  unseen_turn: {min: 0.1, max: 45.0, value: 2.0, unit: deg,
      why: "a view turned this much more than odometry says between two frames was pushed, or the
      odometry jumped: a fast turn leaves at most 1.5 deg between the two, a push or a glitch 3 deg
      and more"}
  unseen_stride: {min: 1, max: 16, value: 4, unit: px,
      why: "the motion check reads every 4th pixel of the colour frame: a 160-column profile,
      fine to 0.4 deg"}
  unseen_search: {min: 8, max: 320, value: 120, unit: px,
      why: "the largest unseen turn looked for, as an image shift: 11 deg, twice a person's push"}
  unseen_min_match: {min: 0.0, max: 1.0, value: 0.5, unit: correlation,
      why: "the two profiles must match at least this well at the best shift; less is too little
      colour in view to tell"}
  unseen_max_gap: {min: 0.05, max: 2.0, value: 0.5, unit: s,
      why: "frames further apart are not compared: the view changes too much in between"}
  floor_band: {value: [0.02, 0.40], unit: m,
      why: "heights of cloud points that belong to an object, not the floor or beyond the garage
      height"}

# Odometry filter (franklin_bt/skills/estimation.py): state x, y, yaw, speed, turn rate.
estimation:
  velocity_lag: {value: 0.15, unit: s,
      why: "time constant by which the base follows a velocity command under the 1 m/s^2 smoother"}
  process_position: {value: 0.002, unit: m/sqrt(s),
      why: "wheel slip and model error in position per sqrt second"}
  process_yaw: {value: 0.01, unit: rad/sqrt(s), why: "model error in heading per sqrt second"}
  process_speed: {value: 0.3, unit: m/s/sqrt(s),
      why: "the base does not follow commands exactly (contacts, smoothing)"}
  process_turn: {value: 0.6, unit: rad/s/sqrt(s), why: "as process_speed, for the turn rate"}
  odometry_position: {value: 0.003, unit: m, why: "odometry quantisation and jitter per reading"}
  odometry_yaw: {value: 0.005, unit: rad, why: "gyro-fused heading jitter per reading"}
  reset_jump: {value: 0.25, unit: m,
      why: "a reading this far from the prediction is an odometry reset, absorbed without moving the
      estimate"}
  pose_history: {min: 0.1, max: 10.0, value: 1.0, unit: s,
      why: "filtered poses kept by time: a frame is placed from the pose at its capture, and the
      oldest a fresh frame can be is camera_timeout (0.5 s)"}

# Path following and turning (franklin_bt/skills/control.py).
control:
  heading_p: {value: 2.0, unit: 1/s,
      why: "heading error to turn rate: turns toward a sub-goal within about half a second without
      overshoot at 0.2 m/s"}
  heading_i: {value: 0.05, unit: 1/s^2,
      why: "a small integral takes out the steady heading error a wheel-speed mismatch leaves"}
  integral_limit: {value: 20.0, unit: rad*s,
      why: "the integral is reset past this, so that it cannot wind up while the robot turns in
      place"}
  subgoal_step: {value: 7, unit: points,
      why: "aiming 7 path points (7 cm) ahead smooths the 1 cm grid's steps without cutting
      corners"}
  switch_radius: {value: 0.07, unit: m,
      why: "a sub-goal within this distance is passed: at the sub-goal spacing, so the aim never
      stalls"}
  path_end_tolerance: {value: 0.01, unit: m,
      why: "the path's last point counts as reached within this: the map's 1 cm resolution"}
  aim_beyond: {min: 0.0, max: 1.0, value: 0.15, unit: m,
      why: "into the garage the last sub-goal is aimed this far past the goal along the path: the
      heading settles instead of swinging onto the point in the last centimetres"}
  cruise_speed: {min: 0.01, max: 0.7, value: 0.2, unit: m/s,
      why: "travel speed: fast enough for a mission in under a minute, slow enough to stop within 2
      cm"}
  fast_speed: {min: 0.01, max: 0.7, value: 0.35, unit: m/s,
      why: "on straight clear stretches; at most 0.5, the lab library's named maximum"}
  final_speed: {min: 0.01, max: 0.7, value: 0.05, unit: m/s,
      why: "slow final approach into the garage, where clearance is 6 cm a side"}
  approach_speed: {min: 0.01, max: 0.7, value: 0.12, unit: m/s,
      why: "along the garage axis before the slow zone: a stop within 1 cm at the 1 m/s^2 smoother"}
  straight_lookahead: {value: 0.6, unit: m,
      why: "path length checked for straightness before speeding up"}
  straight_tolerance: {value: 0.02, unit: m,
      why: "a path that strays less than this from its chord counts as straight"}
  decel: {min: 0.01, max: 5.0, value: 0.5, unit: m/s^2,
      why: "speed is capped by sqrt(2 a d) to the goal, so the robot arrives slowly"}
  min_speed: {min: 0.0, max: 0.7, value: 0.03, unit: m/s,
      why: "never crawl slower than this before the goal: the base ignores tinier commands"}
  turn_first: {value: 60.0, unit: deg,
      why: "with a larger heading error the robot turns in place before driving"}
  max_turn_rate: {value: 1.2, unit: rad/s,
      why: "turn-rate cap while following: sharp enough for sub-goals, gentle on the camera"}
  turn_p: {value: 2.5, unit: 1/s,
      why: "turn-in-place gain: heading error to turn rate, settles a 90 deg turn in about a
      second"}
  turn_min_rate: {value: 0.15, unit: rad/s, why: "turning slower than this stalls the Kobuki"}
  turn_max_rate: {min: 0.05, max: 3.14159, value: 1.5, unit: rad/s,
      why: "turn-in-place speed limit, a third below the base's maximum to keep frames sharp"}
  turn_tolerance: {value: 1.5, unit: deg, why: "heading error accepted at the end of a turn"}

# The mission's map (franklin_bt/skills/mapping.py): landmarks in the odometry frame, rasterised.
mapping:
  resolution: {value: 0.01, unit: m,
      why: "1 cm cells: finer than the clearances kept, coarse enough to plan in milliseconds"}
  border: {value: 1.0, unit: m,
      why: "the grid covers everything known plus this much, and grows with it"}
  association_gate: {value: 0.15, unit: m,
      why: "a detection this close to a known obstacle of its colour is the same obstacle (obstacles
      stand >= 0.35 m apart)"}
  landmark_sigma: {min: 0.001, max: 0.5, value: 0.02, unit: m,
      why: "spread of one view's placing of an obstacle (perception's 1-2 cm at 1-2 m)"}
  landmark_drift: {min: 0.0, max: 1.0, value: 0.05, unit: m/sqrt(m),
      why: "odometry error as a random walk: a landmark's spread in the odometry frame grows by this
      after one metre driven, 10 cm after four; wheel slip makes it real"}
  reset_gate: {min: 0.1, max: 100.0, value: 5.99, unit: chi-square,
      why: "a view whose squared innovation over its expected spread (2 degrees of freedom) exceeds
      this, the 95 % point, disagrees with its landmark"}
  reset_views: {min: 1, max: 20, value: 3, unit: views,
      why: "this many disagreeing views in a row, to the same side, re-initialise a landmark from
      them: a push or a jump of the odometry moved the frame, not the obstacle, and a landmark seen
      long at rest would otherwise creep there at 1 % a view"}
  clear_after: {value: 3, unit: views,
      why: "an obstacle expected in view but missed this many times in a row is cleared"}
  clear_range: {value: 2.5, unit: m,
      why: "only obstacles nearer than this can be cleared by not being seen: farther ones are too
      small to trust a miss"}
  clear_fov_margin: {value: 6.0, unit: deg,
      why: "the expected-in-view test keeps this far inside the image edges"}
  sight_samples: {min: 2, max: 1000, value: 40, unit: count,
      why: "points tested along a line of sight for the garage standing on it: 6 cm apart over 2.5
      m, so a line through the 50 cm deep garage is never missed"}
  occlusion_margin: {min: 0.0, max: 30.0, value: 3.0, unit: deg,
      why: "an obstacle within the angular width of a nearer one, plus this, counts as hidden and is
      not cleared for being missed"}
  occluder_gap: {min: 0.0, max: 1.0, value: 0.1, unit: m,
      why: "a depth-layer cell on an obstacle's line of sight hides it when it stands at least this
      much nearer than the obstacle's face: nearer ones are its own face or the cloud's noise there
      (3 cm RMS at 3 m), so a phantom on a wall can still be cleared"}
  obstacle_margin: {value: 0.05, unit: m,
      why: "clearance kept from obstacles beyond the robot radius: odometry drift plus tracking
      error; more makes 0.5 m gaps impassable"}
  mover_margin: {min: 0.0, max: 2.0, value: 0.25, unit: m,
      why: "kept from a mover's depth-layer cells beyond obstacle_margin (obstacle_layer rule 5): a
      walker's next step lands up to 0.65 m on, and the one who gives way stops 0.25 m short"}
  garage_margin: {value: 0.06, unit: m,
      why: "clearance kept from the garage's outside while driving to or around it"}
  garage_sigma_margin: {min: 0.0, max: 5.0, value: 1.0, unit: sigmas,
      why: "on top of garage_margin, this many times the garage estimate's spread: 1 cm once the
      gate is seen, 5-7.5 cm from walls alone, whose error the pillars beside the robot, out of the
      camera's view, would otherwise meet"}
  goal_search: {value: 0.6, unit: m,
      why: "a goal inside a forbidden area moves to the nearest free cell within this distance"}
  # Where the camera has looked (franklin_bt/skills/viewed_area.py): the robot drives only over
  # ground it has seen.
  view_resolution: {min: 0.01, max: 0.5, value: 0.05, unit: m,
      why: "cells of the viewed-area grid: an obstacle is 5.3 cm across, so a cell never hides one"}
  view_extent: {min: 2.0, max: 100.0, value: 16.0, unit: m,
      why: "side of the viewed-area square centred on the start: generated arenas are at most about
      6 m across, so a mission stays well inside"}
  view_near: {min: 0.0, max: 2.0, value: 0.2, unit: m,
      why: "the D435 measures no depth nearer than about 0.2 m at 640x480, so nearer obstacles
      cannot be placed"}
  view_far: {min: 0.3, max: 10.0, value: 2.0, unit: m,
      why: "ground farther than this counts as unviewed: obstacles are placed within 1-2 cm up to 2
      m"}
  view_fov_margin: {min: 0.0, max: 20.0, value: 3.0, unit: deg,
      why: "a cylinder cut by the image edge starts no landmark: the viewed wedge keeps this far
      inside the 55 deg view"}
  view_tracking_margin: {min: 0.0, max: 0.3, value: 0.02, unit: m,
      why: "the robot strays this far from its path: an unseen obstacle this much beyond touching
      range still matters"}
  view_lookahead: {min: 0.0, max: 5.0, value: 0.6, unit: m,
      why: "path checked for unviewed ground before driving on: the corridor's edges (0.22 m out)
      enter the view 0.56 m ahead, so nearer ground may be unseen"}

# What stands on the floor, whatever its colour (franklin_bt/skills/obstacle_layer.py): room walls,
# furniture, feet; a grid in the odometry frame beside the coloured landmarks.
obstacle_layer:
  resolution: {min: 0.01, max: 0.2, value: 0.03, unit: m,
      why: "cells of the layer: finer than the 5 cm clearance kept, coarse enough that a chair leg
      2 m away gets several of a view's points in its cell"}
  extent: {min: 2.0, max: 100.0, value: 16.0, unit: m,
      why: "side of the layer's square centred on the start, as the viewed area's: arenas with
      their rooms are at most about 8 m across"}
  cloud_stride: {min: 1, max: 16, value: 4, unit: px,
      why: "every 4th row and column of the cloud: 1.3 cm apart at 2 m, finer than a cell"}
  max_range: {min: 0.5, max: 6.0, value: 2.5, unit: m,
      why: "points farther than this neither mark nor clear: the D435's depth noise there nears the
      floor band's 4 cm"}
  min_points: {min: 1, max: 100, value: 3, unit: count,
      why: "hits one view needs in a cell to mark it: one or two are stray points"}
  flying_gap: {min: 0.0, max: 1.0, value: 0.017, unit: m at 1 m,
      why: "a point farther than this times its range squared from each neighbour in its row is a
      flying pixel: four times the D435's depth noise (0.08 px of disparity, 4.2 mm at 1 m)"}
  clear_views: {min: 1, max: 20, value: 2, unit: views,
      why: "views that see through a marked cell before it is free: one noisy view does not open a
      wall, a person who walked away is gone within a fifth of a second"}
  bearing_step: {min: 0.1, max: 5.0, value: 0.5, unit: deg,
      why: "rays traced per view, one per this much bearing: 4.4 cm apart at 2.5 m, so a ray passes
      every other cell"}
  forget_distance: {min: 0.1, max: 100.0, value: 6.0, unit: m,
      why: "a cell not hit again for this much driving is forgotten: odometry drifts about 1 cm a
      metre, and a lap round the garage is 5 m, so walls behind the robot are kept a lap"}
  forget_movers: {value: false, unit: flag,
      why: "rule 5 of obstacle_layer.py: movers' cells forgotten by time, kept farther from
      (mapping.mover_margin) and waited for (behaviours.mover_wait); off, every cell is kept until
      seen through or driven away from. Off until every suite is measured with it on"}
  motion_window: {min: 0.1, max: 10.0, value: 1.0, unit: s,
      why: "a cell hit now that a ray saw as floor this recently, floor for this long before, is
      something that moved in: a walker's foot lands 0.65 m on every 0.7 s, so a crossing walker
      is caught, and a thin leg that flickers between views is not"}
  settled_gap: {min: 0.0, max: 0.5, value: 0.09, unit: m,
      why: "a new hit this near a cell occupied before is that thing again, not one that walked in:
      a 1.5 deg pose error while turning shifts a wall 2 m away by 5 cm, and a person's feet
      land on open floor"}
  side_margin: {min: 0.0, max: 20.0, value: 3.0, unit: deg,
      why: "rays this near the view's sides do not count a cell as seen floor for rule 5: a thing
      turning into view is cut by the image's side there, and the ray passes the part unseen"}
  mover_reach: {min: 0.0, max: 1.0, value: 0.2, unit: m,
      why: "new hits this near a cell that moved in are the same mover's: a leg is 0.12 m across,
      and both legs stand within a hip's width of each other"}
  settle_views: {min: 1, max: 100, value: 5, unit: views,
      why: "an occupancy hit in fewer views than this is a leg that swept by, and the cell keeps
      its time as floor for rule 5: a thing that stands is hit view after view while in sight
      (half a second at the 10 Hz tick), a swinging leg in two or three"}
  mover_memory: {min: 0.2, max: 60.0, value: 3.0, unit: s,
      why: "a mover's cell not hit again for this long is free, in view or not: a walker at 0.9 m/s
      is 2.7 m on by then, and the robot waits less for one (behaviours.mover_wait)"}
  cell_memory: {min: 0.0, max: 600.0, value: 0.0, unit: s,
      why: "rule 6 of obstacle_layer.py: a cell not hit for this long, farther than
      memory_keep_near from the robot, is free; what stood out of view may have walked off. 0, off:
      kept by rules 1-4. Off until every suite is measured with it on"}
  memory_keep_near: {min: 0.0, max: 10.0, value: 0.6, unit: m,
      why: "cells this near the robot's centre are kept whatever their age: the camera sees no wall
      nearer than 0.28 m, 0.33 m ahead of the centre, and a 0.18 m radius and a margin on that
      make the ground the robot may turn or drive into before it sees it"}
  garage_exclusion: {min: 0.0, max: 1.0, value: 0.15, unit: m,
      why: "cells this near the believed garage are its walls, drawn from the garage model: a
      walls-only estimate is up to 10 cm off, and the task keeps cylinders 0.5 m from the garage"}

# Garage model (franklin_bt/skills/garage_estimation.py).
garage_model:
  pillar_gap_tolerance: {value: 0.08, unit: m,
      why: "two pillars are the gate only if their spacing is the gate's within this"}
  ransac_iterations: {value: 300, unit: count,
      why: "with half the points on one wall, 300 draws miss it with a chance below one in a
      million"}
  ransac_band: {value: 0.05, unit: m, why: "inlier band of a wall line: the wall's thickness"}
  ransac_min_inliers: {value: 20, unit: points,
      why: "fewer points than this on a line are not a wall: a pillar's face gives about as many"}
  perpendicular_tolerance: {value: 15.0, unit: deg,
      why: "two wall lines form the garage's corner only this close to 90 deg: depth noise tilts a
      short wall a few degrees"}
  back_wall_min_length: {value: 0.53, unit: m,
      why: "a visible wall longer than a side wall (0.50) must be the back wall"}
  pillar_sigma: {value: [0.02, 4.0], unit: "m, deg",
      why: "uncertainty of a gate-from-pillars estimate"}
  walls_sigma: {value: [0.05, 8.0], unit: "m, deg",
      why: "uncertainty of a corner-from-walls estimate"}
  wall_sigma: {value: [0.15, 30.0], unit: "m, deg", why: "uncertainty of a one-wall estimate"}
  fusion_gate: {value: [0.35, 40.0], unit: "m, deg",
      why: "an estimate farther than this from the fused one is not fused with it"}
  replace_after: {value: 3, unit: views,
      why: "a rival estimate replaces the fused one once it has at least this many consistent views
      and more than the fused one: a few bad views cannot, a wrong estimate cannot last"}
  reset_gate: {min: 0.1, max: 100.0, value: 7.81, unit: chi-square,
      why: "a gate view whose squared difference from the fused gate over both spreads (x, y and
      yaw: 3 degrees of freedom) exceeds this, the 95 % point, disagrees with it"}
  reset_views: {min: 1, max: 20, value: 3, unit: views,
      why: "this many disagreeing gate views in a row, to the same side, restart the estimate from
      them: a push or a jump moved the odometry frame (5 deg turns the garage 17 cm at 2 m), and a
      gate seen long at rest would otherwise follow at 20 % a view"}
  fusion_floor: {value: 0.5, unit: ratio,
      why: "the fused spread stays above this share of one view's: successive views of the same
      walls share their errors"}
  align_range: {min: 0.0, max: 3.0, value: 1.2, unit: m,
      why: "the inner walls correct the gate estimate while the robot centre is this close to the
      garage centre, in front of the entrance: from the staging point (0.9 m) in"}
  align_gate: {min: 0.005, max: 0.3, value: 0.15, unit: m,
      why: "a yellow point is matched to an inner face this close to it: a 5 deg turn the odometry
      missed moves a garage 1.4 m away by 12 cm; seen through the entrance the yellow is inner faces
      only, each point is matched to the nearest face within its extent, and the side faces are
      0.485 m apart"}
  align_face_sigma: {min: 0.001, max: 0.5, value: 0.005, unit: m,
      why: "all of one face's points weigh as one measurement this precise: half a 1 cm cell of the
      garage points; the depth noise (5 mm at 1 m) averages out over a face's cells"}
  align_min_points: {min: 3, max: 1000, value: 10, unit: points,
      why: "a face is used with at least this many 1 cm cells on it: 10 cm of wall"}
  align_max_turn: {min: 0.5, max: 90.0, value: 8.0, unit: deg,
      why: "the inner walls may turn the estimate no farther than this from where the gate last put
      it: a push turns the robot 5 deg, and a larger turn means the walls were matched to the wrong
      faces (from a misplaced staging point)"}
  align_iterations: {min: 1, max: 20, value: 3, unit: count,
      why: "Gauss-Newton steps per view with the points matched anew: a 6 cm error settles in two"}

# Goals (franklin_bt/skills/goals.py), by the task's rules.
goals:
  staging_distance: {value: 0.65, unit: m,
      why: "point on the garage axis in front of the entrance: from here the camera (0.05 m ahead of
      the centre, 55 deg wide) has both pillars, 0.535 m apart, in view with 3 deg to spare"}
  nearest_staging: {min: 0.0, max: 1.0, value: 0.08, unit: m,
      why: "an obstacle may stand 0.5 m in front of the entrance and a room wall 0.35 m, so the
      staging point may move in to here: in front of the gate line the robot still turns in place
      clear of the pillars, 0.27 m to each side"}
  slow_zone: {value: 0.30, unit: m,
      why: "the final approach at final_speed starts when the robot centre is this far in front of
      the gate (its front 12 cm short of it)"}
  short_of_pillar: {value: 0.40, unit: m,
      why: "with one pillar seen, stop this far short of it on the line from the robot: room to turn
      and see the second"}
  short_of_garage: {value: 0.40, unit: m,
      why: "with no pillar seen, stop this far short of the nearest garage point: room to turn and
      drive around it"}
  park_replan_shift: {min: 0.001, max: 0.2, value: 0.01, unit: m,
      why: "Park rebuilds its path when the garage estimate has moved this far since: the clearance
      is 6 cm a side"}
  park_clearance: {min: 0.0, max: 0.2, value: 0.01, unit: m,
      why: "Park refuses a way in that passes a mapped obstacle closer than touching plus this: it
      cannot go round, and beside the gate the obstacle is out of view; 1 cm is the map's placing
      error at that range, well inside the 5 cm the planner keeps, so only an obstacle really in the
      way stops it"}
  final_straight: {min: 0.0, max: 0.5, value: 0.10, unit: m,
      why: "the last stretch into the garage is driven on the path as it stands: a path rebuilt this
      close would turn the robot more than it gains, and the camera sees no wall nearer than 0.28
      m"}
  approach_points: {value: 5, unit: count,
      why: "points from the staging point to the garage centre: a straight final approach, sampled
      for the follower"}

# Planner (franklin_bt/skills/planning.py).
planning:
  heuristic: {value: euclidean, unit: name,
      why: "admissible with sqrt(2) diagonals, so paths are shortest; one of none, euclidean,
      manhattan, chebyshev, octile"}
  comfort_distance: {min: 0.0, max: 1.0, value: 0.10, unit: m,
      why: "beyond the keep-out margin, cells this near to blocked space cost more (Nav2's inflation
      radius): a path through a 0.6 m gap keeps to its middle, 5 cm farther from each side than the
      margin alone, which is what a push or a wheel slip beside an obstacle out of view needs; 0
      turns it off"}
  proximity_cost: {min: 0.0, max: 100.0, value: 2.0, unit: factor,
      why: "a step at the keep-out edge costs 1 + this times its length, falling linearly to 1 at
      comfort_distance: a 10 cm berth costs at most a few cm of detour; 0 turns it off"}

# Behaviour defaults (behaviours/): a tree file may override each per node.
behaviours:
  settle_time: {min: 0.0, max: 5.0, value: 0.15, unit: s,
      why: "after stopping, wait for a frame taken at rest (30 Hz camera, base deceleration)"}
  search_step: {min: 1.0, max: 90.0, value: 20.0, unit: deg,
      why: "search-rotate step: less than the 55 deg field of view, so views overlap"}
  search_max_steps: {min: 1, max: 100, value: 20, unit: count,
      why: "more than a full turn of 20 deg steps, then the search fails"}
  yellow_tolerance: {min: 0.5, max: 20.0, value: 4.0, unit: deg,
      why: "turn-to-most-yellow is done when the yellow centroid is this close to the view's centre:
      finer is lost in noise"}
  yellow_looks: {min: 1, max: 20, value: 4, unit: count,
      why: "turn-to-most-yellow looks at most this often: a garage cut by the image edge needs two
      or three"}
  wiggle_step: {min: 1.0, max: 30.0, value: 5.0, unit: deg,
      why: "look-for-second-pillar turn: small, so the first pillar stays in view"}
  wiggle_count: {min: 1, max: 10, value: 2, unit: count,
      why: "turns each way looking for the second pillar: 10 deg each side covers a pillar just out
      of view"}
  circle_radius: {min: 0.4, max: 3.0, value: 0.95, unit: m,
      why: "drive-around-garage keeps the robot centre this far from the garage centre: from here
      the camera's 55 deg holds both pillars in one view on the entrance's axis and off it by
      more than the 22.5 deg a 45 deg step can leave; at 0.75 m the pillars fall out of the
      picture within 45 deg of the axis. Where a wall is nearer, the leg's goal moves in"}
  circle_step: {min: 5.0, max: 120.0, value: 45.0, unit: deg,
      why: "drive-around-garage advances this far around the garage between looks"}
  circle_detour: {min: 1.0, max: 20.0, value: 2.5, unit: ratio,
      why: "a leg round the garage planned longer than this times the straight line to its goal
      goes the other way round, back over legs driven (a wall closes the way on): it is skipped
      as one with no way to it; round a corner of the garage a leg is at most 1.5 times"}
  close_to_garage: {min: 0.0, max: 5.0, value: 0.65, unit: m,
      why: "closer than this to the garage, drive around it instead of at it: a wall this close
      fills the view"}
  replan_period: {min: 0.1, max: 30.0, value: 1.0, unit: s,
      why: "GoToGoal replans at least this often, and at once when the map changes"}
  placement_memory: {min: 0.0, max: 30.0, value: 3.0, unit: s,
      why: "SetApproachGoal takes the garage from a frame this recent where the newest one sees
      it but places none of it: an obstacle's occlusion shadow can cover a narrow view of the
      garage for as long as the robot stands, and the 30 frames of a turn's last 3 s saw it
      from a heading or two away; the garage does not move, odometry drifts millimetres"}
  arrival_tolerance: {min: 0.0, max: 2.0, value: 0.05, unit: m,
      why: "GoToGoal succeeds this close to its goal (or to the free cell nearest it when the goal
      itself is forbidden)"}
  max_fruitless_plans: {value: 5, unit: count,
      why: "paths in a row that end short of the goal before GoToGoal fails: no loop is unbounded"}
  replan_garage_moved: {min: 0.0, max: 1.0, value: 0.03, unit: m,
      why: "a garage estimate that moved farther than this since the last plan moves its keep-out
      walls by more than the 1 cm grid and a safety margin: plan again"}
  mover_wait: {min: 0.0, max: 30.0, value: 2.0, unit: s,
      why: "a path blocked by a mover's cells only (obstacle_layer rule 5) is waited for this long
      before planning round them: a walker crossing at 0.9 m/s clears the robot's 0.45 m corridor
      and their own 0.3 m in under a second, and one who stands aside for the robot is waited
      for twice that"}
  look_before_driving: {value: true, unit: flag,
      why: "GoToGoal and DriveAroundGarage turn to look at ground beside their path that the camera
      has not seen before driving over it: the 55 deg view misses obstacles beside the robot"}
  look_limit: {min: 0, max: 50, value: 8, unit: count,
      why: "turns to look at unviewed ground per goal before driving on regardless: two at a start,
      one per sharp bend; no loop is unbounded"}
  escape_depth: {min: 0.0, max: 0.5, value: 0.02, unit: m,
      why: "a robot this far inside an obstacle's keep-out disc (odometry drift, a map put right)
      first drives straight out to the nearest free cell: the path follower aims 7 points on and
      would cut across the disc; within this the cut stays inside the margin"}
  escape_speed: {min: 0.01, max: 0.3, value: 0.08, unit: m/s,
      why: "the straight way out of a keep-out disc is a few centimetres, driven slowly as it may be
      tail first"}
  verify_turn_angle: {min: 5.0, max: 90.0, value: 30.0, unit: deg,
      why: "verify-entrance turn when no pillar is in view: half the field of view, so views
      overlap"}
  verify_tolerance: {min: 0.01, max: 1.0, value: 0.10, unit: m,
      why: "verify-entrance fails when a pillar shows farther than this from where the garage
      estimate puts it: the staging point was then misplaced (from 0.65 m both pillars fit the view
      with 3 deg, 3 cm, to spare), and the inner-wall alignment corrects only a few centimetres"}
  verify_turn_limit: {min: 1, max: 30, value: 10, unit: count,
      why: "verify-entrance gives up after this many turns: 300 deg, nearly all the way round"}
  bumper_back_off_distance: {min: 0.0, max: 0.5, value: 0.10, unit: m,
      why: "bumper-guard recovery backs up this far"}
  reverse_speed: {min: 0.01, max: 0.3, value: 0.08, unit: m/s,
      why: "reversing (the bumper guard's back-off, BackUp) is this slow: nothing behind the robot
      is seen"}
  bumper_retries: {min: 0, max: 10, value: 2, unit: count,
      why: "a press may be a glitch or a nudge: the guard stops at once, backs off and restarts the
      phases, at most twice, then fails"}
  back_up_distance: {min: 0.0, max: 0.5, value: 0.10, unit: m,
      why: "a failed approach reverses this far before looking round: room to turn, short because
      nothing behind is seen"}
  look_around_step: {min: 10.0, max: 180.0, value: 60.0, unit: deg,
      why: "six looks make a full turn; the 5 deg between two 55 deg views are seen in the frames
      taken while turning"}
  find_time_limit: {min: 1.0, max: 3600.0, value: 60.0, unit: s,
      why: "finding the garage: 18 looks of 20 deg with settling take about 40 s"}
  reach_time_limit: {min: 1.0, max: 3600.0, value: 150.0, unit: s,
      why: "one attempt at the entrance: the slowest hard-suite runs need about 100 s"}
  park_time_limit: {min: 1.0, max: 3600.0, value: 60.0, unit: s,
      why: "the last 0.5 m at the slow speed with alignment stops take about 20 s"}
  stopped_speed: {min: 0.0, value: 0.005, unit: m/s,
      why: "Stop succeeds once the filtered speed is below this"}

# The runner (franklin_bt/bt/runner.py).
runner:
  tick_rate: {min: 1.0, max: 100.0, value: 10.0, unit: Hz,
      why: "the Kobuki wants a velocity command about every 0.1 s, or it stops"}
  time_limit: {min: 0.1, max: 86400.0, value: 300.0, unit: s,
      why: "a mission still running after this much time fails (cli.md default)"}
  warm_up_timeout: {min: 0.0, max: 600.0, value: 120.0, unit: s,
      why: "on the lab robot the first tick waits for the warm-up (filterpy, numba's kernels) at
      most this long; a fresh install compiles every kernel in 10-20 s on a 2-core laptop"}

# The emergency stop from the raw cloud (behaviours/emergency_stop.py).
safety:
  cloud_stride: {min: 1, max: 16, value: 4, unit: px,
      why: "every 4th row and column: a 5 cm cylinder at 1 m is still 8 samples wide, and the check
      costs a sixteenth"}
  floor_clearance: {min: 0.0, max: 0.3, value: 0.04, unit: m,
      why: "points lower than this are floor: depth noise at 1.5 m is about 1 cm, and the Kobuki
      climbs 1.2 cm"}
  top: {min: 0.05, max: 3.0, value: 0.40, unit: m,
      why: "points higher than the robot (0.385 m) cannot hit it"}
  side_margin: {min: 0.0, max: 0.5, value: 0.02, unit: m,
      why: "the swept corridor is the robot's width plus this on each side"}
  front_margin: {min: 0.0, max: 1.0, value: 0.04, unit: m,
      why: "stop with at least this between bumper and object"}
  latency: {min: 0.0, max: 2.0, value: 0.2, unit: s,
      why: "a frame's age plus one tick plus the base's response, driven at full speed before
      braking starts"}
  deceleration: {min: 0.05, max: 10.0, value: 1.0, unit: m/s^2,
      why: "the base's braking, as the velocity smoother's limit (robot.max_linear_accel)"}
  min_points: {min: 1, max: 10000, value: 12, unit: count,
      why: "fewer points in the corridor are noise or flying pixels at depth edges, not an object"}
  confirm_clouds: {min: 1, max: 5, value: 2, unit: clouds,
      why: "something in the corridor stops the robot when this many clouds in a row show it: a
      ghost cluster of false depth lasts one frame, a real object stays; the corridor is longer
      by the wait (camera.cloud_rate), so the robot still stops short of it"}
  garage_margin: {min: 0.0, max: 0.5, value: 0.05, unit: m,
      why: "points this close to the believed garage are its walls (the estimate is good to about 1
      cm): parking drives toward them"}
  freeze_stride: {min: 1, max: 64, value: 8, unit: px,
      why: "a repeated picture (a frozen camera) is found comparing every 8th row and column: 4800
      pixels, never all equal in two real frames of a view with structure"}
  freeze_window: {min: 0.0, max: 5.0, value: 0.3, unit: s,
      why: "the same picture for this long (9 frames at 30 Hz) is a hung driver, not chance; the
      repeats before are skipped, not used, so a stale view is never placed from a new pose"}
  freeze_min_contrast: {min: 0.0, max: 64.0, value: 6.0, unit: 8-bit levels,
      why: "a view whose sampled pixels spread less than this (standard deviation) is uniform, dark
      or saturated: clipped or flat, two live pictures of it may be equal, so equality proves
      nothing; a view with an edge or an object in it spreads far more"}
  camera_timeout: {min: 0.05, max: 10.0, value: 0.5, unit: s,
      why: "no new cloud for this long (15 frames at 30 Hz) and the robot is blind: it holds still"}

# The lab robot (franklin run --robot turtlebot).
lab:
  watchdog_late: {min: 0.05, max: 2.0, value: 0.3, unit: s,
      why: "a tick later than its period by this much means the tree is no longer in control: the
      base is stopped"}
  watchdog_poll: {min: 0.001, max: 0.5, value: 0.02, unit: s,
      why: "how often the watchdog checks; a small share of its 0.3 s allowance"}
  stop_repeats: {min: 1, max: 20, value: 3, unit: count,
      why: "zero velocities sent on a stop, so one lost message cannot leave the base driving"}
  startup_timeout: {min: 0.5, max: 120.0, value: 10.0, unit: s,
      why: "waiting longer than this for the first odometry and camera messages means the driver is
      not running"}

# The pre-flight check (franklin check --robot turtlebot, franklin_bt/missions/preflight.py).
check:
  listen: {min: 0.5, max: 60.0, value: 3.0, unit: s,
      why: "ROS time spent reading the topics: 90 colour frames and 45 clouds, enough for a rate
      and a 95th-percentile latency"}
  poll: {min: 0.001, max: 0.1, value: 0.005, unit: s,
      why: "how often a topic's newest message is looked at: a latency is measured to within this"}
  rate_share: {min: 0.1, max: 1.0, value: 0.8, unit: ratio,
      why: "a topic slower than this share of its configured rate (camera.frame_rate,
      camera.cloud_rate, robot.odometry_rate) starves what the tree reads"}
  stale_periods: {min: 1.0, max: 100.0, value: 5.0, unit: periods,
      why: "a topic with nothing for this many of its periods at the end of the listening has
      stopped"}
  max_colour_latency: {min: 0.0, max: 2.0, value: 0.15, unit: s,
      why: "colour frames older than this on arrival leave the detections of a turning robot off
      by more than the detector's own error (0.15 s at 1 rad/s is 8.6 degrees before the
      latency compensation)"}
  max_cloud_latency: {min: 0.0, max: 2.0, value: 0.2, unit: s,
      why: "the emergency stop's corridor is sized for a cloud this old (safety.latency): an older
      one and the robot may not stop short"}
  max_odometry_latency: {min: 0.0, max: 1.0, value: 0.05, unit: s,
      why: "the Kobuki publishes at 50 Hz with about 10 ms delay; beyond this the pose a frame is
      matched to is stale"}
  min_depth_share: {min: 0.0, max: 1.0, value: 0.2, unit: ratio,
      why: "a cloud with depth in fewer pixels than this is a covered lens, a wrong emitter
      setting or depth not streaming: a standing robot sees at least the floor ahead"}
  focal_share: {min: 0.0, max: 1.0, value: 0.05, unit: ratio,
      why: "a focal length this far from the config's is another camera or resolution: the
      cloud and the detections would disagree"}
  centre_px: {min: 0.0, max: 200.0, value: 20.0, unit: px,
      why: "a principal point this far from the config's is another calibration or resolution"}
  push_distance: {min: 0.005, max: 1.0, value: 0.05, unit: m,
      why: "the push by hand odometry must follow: far beyond its noise, an easy shove"}
  prompt_timeout: {min: 1.0, max: 600.0, value: 20.0, unit: s,
      why: "how long a hands-on line waits, after Enter, for what it asked for"}

# Fitting the colour bands to labelled frames (franklin calibrate,
# franklin_bt/skills/colour_fit.py).
calibrate:
  steps: {value: [8, 4, 2, 1], unit: hue steps,
      why: "a bound moves by the first step while that helps, then by each smaller one: warm or
      dim light moves a paint's hue by a few steps and its value by tens, and 1 is the finest"}
  sv_scale: {min: 0.1, max: 20.0, value: 3.0, unit: ratio,
      why: "saturation and value bounds move this many times the hue's step: their scale is 255
      to the hue's 180, and the light moves them further"}
  background_weight: {min: 0.0, max: 100.0, value: 3.0, unit: ratio,
      why: "of bands that agree with as many labels, the one taking more of the frames with the
      colour and less of those without wins; a pixel of background costs this many of paint, so
      a band does not grow into what both kinds of frame show"}
  floor_rows: {min: 1, max: 480, value: 80, unit: rows,
      why: "the bottom of a frame is floor, as on the lab's frames (colour-stats' floor rows)"}
  max_floor_share: {min: 0.0, max: 1.0, value: 0.02, unit: ratio,
      why: "a band taking more of the floor rows than this, in a frame labelled without its
      colour, is a band of the floor: refused"}
  max_frame_share: {min: 0.0, max: 1.0, value: 0.15, unit: ratio,
      why: "a band taking more of a frame labelled without its colour than this is a band of the
      walls or the room: refused"}

# The live view in Rerun (franklin run --view, franklin_bt/viz/live_view.py).
view:
  rate: {min: 0.1, max: 30.0, value: 5.0, unit: Hz,
      why: "views a second of the mission's clock: a person follows the run at this rate, and the
      tick pays for a snapshot only this often"}
  cloud_stride: {min: 1, max: 64, value: 8, unit: px,
      why: "every 8th row and column of the cloud, 4,800 points: the scene's shape, at a
      sixty-fourth of the cost"}
  jpeg_quality: {min: 10, max: 100, value: 75, unit: percent,
      why: "colour frames to the viewer as JPEG: about 40 kB a frame instead of 900 kB raw"}
  height_colours: {value: [0.0, 0.5], unit: m,
      why: "cloud points from the floor (blue) to the top of the garage and above (red)"}
  viewer_port: {min: 1, max: 65535, value: 9876, unit: port,
      why: "Rerun's own default: a viewer already listening on 127.0.0.1 there is used, else one
      is started there"}

# Recording a mission (--record DIR) and replaying it (franklin replay).
recording:
  compress_level: {min: 0, max: 9, value: 1, unit: zlib level,
      why: "level 1 keeps a frame's compression near 0.1 s of one core, off the control loop; level
      6 saves only 5 %"}
  cloud_unit: {min: 0.0001, max: 0.1, value: 0.001, unit: m,
      why: "clouds are stored as int16 in this unit: the D435's own depth unit, so nothing it
      measured is lost"}
  queue_frames: {min: 1, max: 10000, value: 60, unit: frames,
      why: "frames waiting for the writer thread; beyond this the oldest waiting frame is dropped
      (and counted), never the control loop"}
  video_fps: {min: 0.1, max: 120.0, value: 10.0, unit: Hz,
      why: "one picture per tick of the 10 Hz tree: the replay plays at real speed"}
  video_width: {min: 64, max: 7680, value: 1280, unit: px,
      why: "camera view (640 px) beside the map, each 640 px wide"}

# ROS 1 bags (franklin run --record FILE.bag, franklin replay FILE.bag): the lab robot's
# topic names (D435 configuration), so a bag from `rosbag record` there replays as it is.
# A bag from this project writes colour as `<colour>/compressed` (JPEG) and depth as
# `<depth>/compressedDepth` (PNG), as image_transport names them; replay reads those, or
# the raw Image topics, or the point cloud.
bag:
  colour: {value: /camera/color/image_raw, unit: topic,
      why: "the D435 colour stream (sensor_msgs/Image bgr8) as robolab_turtlebot subscribes it"}
  colour_info: {value: /camera/color/camera_info, unit: topic,
      why: "the colour camera's intrinsics beside its stream"}
  depth: {value: /camera/depth_registered/image_raw, unit: topic,
      why: "depth registered to colour, 16UC1 mm: the organised cloud the tree reads, one value
      a pixel"}
  depth_info: {value: /camera/depth_registered/camera_info, unit: topic,
      why: "the registered depth's intrinsics: each pixel's ray, so the cloud is rebuilt from
      depth"}
  cloud: {value: /camera/depth_registered/points, unit: topic,
      why: "the organised cloud robolab_turtlebot subscribes (read from lab bags; this project
      records depth instead, at a tenth of the size)"}
  odometry: {value: /odom, unit: topic, why: "the Kobuki's odometry (nav_msgs/Odometry)"}
  bumper: {value: /mobile_base/events/bumper, unit: topic,
      why: "the Kobuki's bumper presses and releases (kobuki_msgs/BumperEvent)"}
  button: {value: /mobile_base/events/button, unit: topic,
      why: "the Kobuki's button presses and releases (kobuki_msgs/ButtonEvent)"}
  velocity: {value: /mobile_base/commands/velocity, unit: topic,
      why: "geometry_msgs/Twist commands to the base"}
  sound: {value: /mobile_base/commands/sound, unit: topic,
      why: "the sounds the tree plays (kobuki_msgs/Sound commands)"}
  reset_odometry: {value: /mobile_base/commands/reset_odometry, unit: topic,
      why: "std_msgs/Empty: the odometry is reset"}
  tf: {value: /tf, unit: topic, why: "the camera's mount on the base (tf2_msgs/TFMessage)"}
  ticks: {value: /franklin/ticks, unit: topic,
      why: "the tree's statuses and blackboard writes per tick (std_msgs/String, JSON)"}
  run: {value: /franklin/run, unit: topic,
      why: "what ran and how it ended (std_msgs/String, JSON): tree, robot, world, outcome"}
  base_frame: {value: base_footprint, unit: name, why: "the Kobuki's frame on the floor"}
  camera_frame: {value: camera_color_optical_frame, unit: name,
      why: "the realsense driver's colour optical frame: x right, y down, z forward"}
  colour_format: {value: jpeg, unit: name,
      why: "jpeg: a tenth of the size, perception finds the same objects to a millimetre or
      two; png: every colour exact, for a replay that must decide exactly as the run did"}
  jpeg_quality: {min: 50, max: 100, value: 80, unit: percent,
      why: "colour frames as JPEG at this quality: a simulated mission frame takes 72 kB at 80,
      117 kB at 90 and 164 kB at 95, while perception differs from the exact frame's on about
      3 frames in 100 at 80 and at 90 alike, and placed objects move 3 mm (95th percentile):
      a blob at a threshold flips at any quality (franklin perf recording)"}
  png_level: {min: 0, max: 9, value: 1, unit: zlib level,
      why: "depth PNG compression, with PNG's row filters and Huffman coding alone (zlib's
      huffman-only strategy): depth in disparity steps leaves small residuals and few repeats,
      so this takes 124 kB and 15 ms a frame where the default strategy takes 140 kB at level
      1 and 110 kB at level 6 for 48 ms"}

# Limits on the files the tools read (franklin_bt/core/yamlfile.py and the readers on it).
# Files travel between users: one built to be expensive is refused in one line before it
# is walked. Each limit is far beyond any real arena, tree or recording.
input:
  file_bytes: {min: 1024, max: 1073741824, value: 1048576, unit: bytes,
      why: "a world, tree or config file is a few kB; 1 MiB is read and checked in milliseconds"}
  yaml_depth: {min: 4, max: 200, value: 32, unit: levels,
      why: "the deepest real file nests about 15 levels (a tree's composites); PyYAML builds
      recursively, so this keeps far from Python's stack limit"}
  yaml_nodes: {min: 100, max: 10000000, value: 100000, unit: values,
      why: "a real file holds a few hundred values; this bounds the memory a file can ask for"}
  list_items: {min: 10, max: 1000000, value: 10000, unit: items,
      why: "no real list or mapping has more than a few dozen entries"}
  text_chars: {min: 10, max: 1000000, value: 2000, unit: characters,
      why: "a name, a description or a path is a line or a paragraph; a longer one is drawn into
      pictures and logs"}
  obstacles: {min: 1, max: 100000, value: 500, unit: count,
      why: "a 10 x 10 m room holds 500 cylinders 0.45 m apart; the overlap check is quadratic in
      this"}
  people: {min: 1, max: 10000, value: 50, unit: count,
      why: "a lab full of students is a few dozen people; each is stepped at the physics rate
      and drawn in every frame"}
  clutter: {min: 1, max: 100000, value: 200, unit: count,
      why: "a lab's furniture and people are a few dozen items; each is drawn in every frame that
      sees it"}
  faults: {min: 1, max: 100000, value: 200, unit: count,
      why: "a fault suite puts one in a world; 200 is a fault every 1.5 s of a 5-minute run"}
  world_extent: {min: 1.0, max: 100000.0, value: 100.0, unit: m,
      why: "every position within this of the origin, and no room, garage or obstacle larger: a lab
      arena is 5 m across, and the solvability check and the pictures grid the whole world"}
  tree_nodes: {min: 10, max: 1000000, value: 5000, unit: nodes,
      why: "the packaged trees have 60 nodes with their includes"}
  include_depth: {min: 1, max: 100, value: 16, unit: levels,
      why: "the packaged trees include three levels deep"}
  image_bytes: {min: 1024, max: 1073741824, value: 67108864, unit: bytes,
      why: "a 640x480 frame is at most 1 MB as PNG or BMP; 64 MiB leaves room for any format"}
  cloud_bytes: {min: 1024, max: 4294967296, value: 67108864, unit: bytes,
      why: "a 480x640x3 float64 cloud is 7.4 MB"}
  frame_side: {min: 64, max: 100000, value: 4096, unit: px,
      why: "a recorded frame's array may be no wider or taller: the D435 streams at most 1920x1080"}
  recording_events_bytes: {min: 1024, max: 17179869184, value: 268435456, unit: bytes,
      why: "a recording's events.jsonl grows by about 5 kB a second: a 5-minute run writes 1.5 MB"}
