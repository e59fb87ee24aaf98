# The simulated TurtleBot's, the world generator's and the benchmarks' parameters, in the
# form of robot.yaml. Loaded beside it everywhere but on the lab robot, which has no use
# for them: a robot program that reaches for one fails at once.
simulator:
  physics_rate: {value: 100.0, unit: Hz,
      why: "twice the required 50 Hz, so a 0.7 m/s robot moves 7 mm a step and contacts are resolved
      finely"}
  contact_tolerance: {value: 0.001, unit: m,
      why: "a gap this small counts as touching, so a robot stopped against a wall stays in
      contact"}
  contact_bisections: {value: 8, unit: count,
      why: "halvings of a blocked step: places the robot within 7 mm / 256 of the contact"}
  white_balance_reference: {min: 2000.0, max: 15000.0, value: 6500.0, unit: K,
      why: "the light the simulated camera's colours are balanced for: under it the paint has the
      real frames' statistics"}
  channel_wavelengths: {value: [465.0, 540.0, 610.0], unit: nm,
      why: "where the camera's blue, green and red filters pass most: the light's spectrum is read
      there to tint each channel"}
  darkest_floor: {min: 0.0, max: 1.0, value: 0.5, unit: ratio,
      why: "a light gradient never darkens the floor below this share of its paint: a lab has lamps
      everywhere"}
  step_length: {min: 0.2, max: 1.2, value: 0.65, unit: m,
      why: "a walker's step, heel to heel: adults take about 110 steps a minute at 1.2 m/s; a leg
      swings from half a step behind the body to half a step ahead"}
  give_way: {min: 0.0, max: 2.0, value: 0.25, unit: m,
      why: "a walker stands while the robot's disc is this close to where their next step lands
      (half a step ahead), as people give way, late: every contact is the robot's doing"}
  contact_min_height: {value: 0.02, unit: m,
      why: "clutter lower than this (a tape, a cable) is driven over, not bumped: the Kobuki's
      bumper sits higher"}
  top_light: {min: 0.0, max: 1.0, value: 1.0, unit: ratio,
      why: "brightness of an upward face (a tape, a box's top): the ceiling lamps light it fully"}
  underside_light: {min: 0.0, max: 1.0, value: 0.45, unit: ratio,
      why: "brightness of a downward face (a seat or table top seen from below): lit only by what
      the floor throws back"}
  room_wall_height: {value: 0.6, unit: m,
      why: "grey arena walls are taller than the camera, so the robot cannot see over them up
      close"}
  parked_speed: {value: 0.01, unit: m/s,
      why: "below this the robot counts as stopped for the parked rule"}
  back_wall_tolerance: {value: 0.01, unit: m,
      why: "the task tolerates a light touch of the back wall: the footprint may reach this far into
      it"}
  noise_bank_size: {value: 8, unit: frames,
      why: "pre-drawn depth-noise frames, cycled at random offsets: per-frame noise at the cost of a
      lookup"}
  colour_noise: {value: 1.0, unit: levels,
      why: "per-frame sensor noise of the colour image (std, each pixel): no two real frames are
      equal, which is how a frozen camera is told apart"}
  light_azimuth: {value: 40.0, unit: deg,
      why: "direction the room light comes from; faces toward it are brightest"}
  ambient: {value: 0.72, unit: ratio,
      why: "share of brightness a face gets with its back to the light; real walls differ by about
      25 %"}
  odometry_latency: {min: 0.0, max: 1.0, value: 0.01, unit: s,
      why: "a Kobuki odometry message reaches the program about 10 ms after its stamp
      (serial link and the driver's loop)"}
  odometry_latency_jitter: {min: 0.0, max: 1.0, value: 0.004, unit: s,
      why: "the delay above varies by up to this much, message to message"}
  colour_latency: {min: 0.0, max: 1.0, value: 0.035, unit: s,
      why: "a D435 colour frame over USB 3 and ROS reaches the program tens of
      milliseconds after its capture"}
  colour_latency_jitter: {min: 0.0, max: 1.0, value: 0.01, unit: s,
      why: "the colour delay varies by up to this much, frame to frame"}
  cloud_latency: {min: 0.0, max: 1.0, value: 0.1, unit: s,
      why: "registering depth to colour and serialising the cloud puts it about 0.1 s
      behind its capture"}
  cloud_latency_jitter: {min: 0.0, max: 1.0, value: 0.02, unit: s,
      why: "the cloud delay varies by up to this much, cloud to cloud"}
  button_delay: {min: 0.0, max: 60.0, value: 0.5, unit: s,
      why: "in the simulator the start button is pressed this long after launch, once the tree is
      waiting for it"}

# The simulated D435's depth (robot/sim/depth_sensor.py, docs/depth-camera.md): stereo from
# two infrared imagers, as the lab's realsense driver publishes it at 640x480, registered to
# colour, with no post-processing filter. A world's `sensors.depth_camera` may override any of
# these; `sensors.depth_model: ideal` replaces the whole model with true depth plus white noise.
depth_camera:
  baseline: {min: 0.01, max: 0.5, value: 0.050, unit: m,
      why: "the distance between the D435's two infrared imagers: disparity is f B / z"}
  focal: {min: 100.0, max: 2000.0, value: 385.0, unit: px,
      why: "the depth imagers' focal length at 640x480: disparity, its steps and its noise are in
      their pixels, not the colour camera's"}
  principal_column: {min: 0.0, max: 2000.0, value: 320.0, unit: px,
      why: "the left imager's principal column: the band at its left edge that the right imager
      cannot see is as wide as the disparity there, and mostly outside the colour camera's
      narrower field"}
  subpixel_step: {min: 0.001, max: 1.0, value: 0.03125, unit: px,
      why: "disparity is measured in 1/32 px steps: depth comes in steps of 1.6, 6.5 and 14.6 mm at
      1, 2 and 3 m"}
  pixel_noise: {min: 0.0, max: 1.0, value: 0.05, unit: px,
      why: "the pixel-scale part of the subpixel noise; with the waves it makes the 0.08 px RMS of
      a D435 on a well-lit, textured surface"}
  pixel_noise_width: {min: 0.0, max: 10.0, value: 1.5, unit: px,
      why: "the pixel-scale noise is smoothed over this (a Gaussian's std, colour px): the
      matcher's window spans several pixels, so neighbours share most of their support, as the
      D435's published lateral noise of 1-2 px shows; 0 makes it white"}
  wave_noise: {min: 0.0, max: 1.0, value: 0.06, unit: px,
      why: "the spatially correlated part: the 'egg carton' waves of a flat surface, which averaging
      pixels or a few frames does not remove"}
  wave_cell: {min: 4, max: 320, value: 40, unit: px,
      why: "the waves' size on the colour image: a pattern of bumps a few centimetres across at 1 m,
      as flat walls show in a D435's cloud"}
  wave_period: {min: 0.1, max: 600.0, value: 4.0, unit: s,
      why: "the waves drift: over this long the pattern turns into a new one, so a pixel's depth
      varies slowly and ten frames (a third of a second) keep nearly the same waves"}
  frame_jitter: {min: 0.0, max: 1.0, value: 0.02, unit: px,
      why: "a whole frame's disparity moves by this much (std) from frame to frame: the mean of a
      60x100 px patch at 2 m moves about 4 mm, as on a real D435"}
  bias_max: {min: 0.0, max: 1.0, value: 0.06, unit: px,
      why: "a disparity offset drawn once per run up to this: depth up to 0.6 % off at 2 m, within
      the 2 % of Intel's Z-accuracy figure for a calibrated unit"}
  search_range: {min: 16, max: 512, value: 126, unit: px,
      why: "disparities the sensor searches: nearer than f B / 126 (0.15 m, its min-Z) there is no
      depth"}
  depth_unit: {min: 0.0001, max: 0.01, value: 0.001, unit: m,
      why: "the driver's 16-bit depth unit: depth is rounded to it"}
  edge_jump: {min: 0.1, max: 100.0, value: 1.0, unit: px,
      why: "a disparity step larger than this between neighbouring pixels is a depth edge, where
      the stereo match's window sees both sides"}
  edge_window: {min: 0, max: 10, value: 2, unit: px,
      why: "pixels this close to a depth edge (colour pixels, on either side) may match a mix of
      both sides: the flying pixels of a D435 cloud"}
  flying_share: {min: 0.0, max: 1.0, value: 0.5, unit: ratio,
      why: "the share of the pixels by an edge that come out somewhere between the two sides"}
  thin_lost: {min: 0.0, max: 20.0, value: 1.0, unit: px,
      why: "a foreground run narrower than this in the depth imagers' pixels gets no depth: its
      background fills the match window"}
  thin_full: {min: 0.0, max: 40.0, value: 3.0, unit: px,
      why: "a run wider than this gets depth as any surface; between the two, a share of its pixels
      in proportion: thin legs at range come out sparse"}
  reflectance_lost: {min: 0.0, max: 1.0, value: 0.08, unit: ratio,
      why: "a surface reflecting this little of the projector's infrared gives no depth: black
      cloth, black plastic"}
  reflectance_full: {min: 0.0, max: 1.0, value: 0.30, unit: ratio,
      why: "a surface reflecting this much gives full depth; between the two, a share of its
      pixels in proportion"}
  return_range: {min: 0.1, max: 20.0, value: 2.5, unit: m,
      why: "beyond this the projector's return weakens as the square of the range: a dark surface
      that gives depth at 1 m comes out sparse at 4 m"}
  grazing_lost: {min: 0.0, max: 90.0, value: 3.0, unit: deg,
      why: "floor seen this flat or flatter gives no depth (5.7 m away for the camera's 0.30 m):
      the pattern and the texture are smeared along the ray"}
  grazing_full: {min: 0.0, max: 90.0, value: 8.0, unit: deg,
      why: "floor seen at least this steeply (nearer than 2.1 m) gives full depth; between, a share
      in proportion"}
  shiny_patches: {min: 0, max: 50, value: 2, unit: count,
      why: "patches of polished floor in a world, drawn once from its seed where the floor shows:
      they mirror the projector away"}
  shiny_radius: {value: [0.1, 0.3], unit: m, why: "the patches' radii are drawn from this range"}
  shiny_loss: {min: 0.0, max: 1.0, value: 0.9, unit: ratio,
      why: "the share of a shiny patch's pixels without depth"}
  ghost_rate: {min: 0.0, max: 1.0, value: 0.01, unit: per frame,
      why: "a cluster of false points in free space, a mismatch of a repeated pattern, in one frame
      of a hundred: about nine a minute at the cloud's 15 Hz"}
  ghost_radius: {value: [3, 12], unit: px, why: "a ghost cluster's radius is drawn from this range"}
  ghost_depth: {value: [0.3, 2.5], unit: m, why: "a ghost cluster's depth is drawn from this range"}
  # The near-infrared reflectance of each paint (850 nm, the projector's): what decides
  # whether a surface gives depth; a colour a world gives as HSV reflects its value's share.
  reflectance:
    floor: {min: 0.0, max: 1.0, value: 0.35, unit: ratio, why: "grey linoleum, a mid reflector"}
    room_wall: {min: 0.0, max: 1.0, value: 0.6, unit: ratio,
        why: "light grey painted board reflects well"}
    background: {min: 0.0, max: 1.0, value: 0.4, unit: ratio,
        why: "the lab beyond the arena, on average"}
    yellow: {min: 0.0, max: 1.0, value: 0.6, unit: ratio,
        why: "painted cardboard reflects infrared well"}
    violet: {min: 0.0, max: 1.0, value: 0.5, unit: ratio,
        why: "painted cardboard: violet paint reflects infrared well"}
    red: {min: 0.0, max: 1.0, value: 0.55, unit: ratio,
        why: "painted cylinders: red reflects infrared well"}
    green: {min: 0.0, max: 1.0, value: 0.45, unit: ratio, why: "painted cylinders, a mid reflector"}
    blue: {min: 0.0, max: 1.0, value: 0.45, unit: ratio, why: "painted cylinders, a mid reflector"}
    metal: {min: 0.0, max: 1.0, value: 0.2, unit: ratio,
        why: "dark steel legs: mostly mirrored away, sparse depth"}
    chair_red: {min: 0.0, max: 1.0, value: 0.5, unit: ratio,
        why: "red plastic seats, a mid reflector"}
    wood_orange: {min: 0.0, max: 1.0, value: 0.6, unit: ratio,
        why: "lacquered wood reflects infrared well"}
    wood_brown: {min: 0.0, max: 1.0, value: 0.5, unit: ratio,
        why: "brown wood and chipboard, mid reflectors"}
    table_red: {min: 0.0, max: 1.0, value: 0.5, unit: ratio,
        why: "a painted edge band, a mid reflector"}
    table_yellow: {min: 0.0, max: 1.0, value: 0.6, unit: ratio,
        why: "a painted edge band, a mid reflector"}
    denim: {min: 0.0, max: 1.0, value: 0.45, unit: ratio,
        why: "indigo dye reflects near infrared: jeans give depth"}
    shirt: {min: 0.0, max: 1.0, value: 0.7, unit: ratio, why: "light cloth reflects infrared well"}
    skin: {min: 0.0, max: 1.0, value: 0.6, unit: ratio, why: "skin reflects near infrared well"}
    tape_yellow: {min: 0.0, max: 1.0, value: 0.6, unit: ratio,
        why: "a painted blade reflects infrared well"}
    chipboard: {min: 0.0, max: 1.0, value: 0.5, unit: ratio,
        why: "pressed wood chips, a mid reflector"}
    cardboard: {min: 0.0, max: 1.0, value: 0.65, unit: ratio,
        why: "brown card reflects infrared well"}
    robot_dark: {min: 0.0, max: 1.0, value: 0.1, unit: ratio,
        why: "black plastic, another robot's shell: carbon black absorbs the infrared, so its
        depth is sparse"}
    white: {min: 0.0, max: 1.0, value: 0.8, unit: ratio, why: "white paint reflects infrared best"}

# Paint colours in OpenCV HSV (H 0-179), mean and per-pixel texture standard deviation,
# measured on real lab frames (third-party data, not in this repository).
colours:
  yellow: {value: [29, 168, 206], unit: hsv,
      why: "garage paint, real mean H29 S168 V159; V before shading, which darkens it by about 23 %
      on average"}
  yellow_std: {value: [1.7, 15, 17], unit: hsv, why: "real texture of the garage paint"}
  violet: {value: [124, 128, 118], unit: hsv,
      why: "pillar paint, real mean H124 S128 V92, dark and close to the threshold V bound; V before
      shading"}
  violet_std: {value: [3.7, 14, 8.0], unit: hsv, why: "real texture of the pillar paint"}
  red: {value: [4, 220, 170], unit: hsv, why: "red cylinder, real mean H5 S220 V139, brighter core"}
  red_std: {value: [1.5, 20, 20], unit: hsv, why: "real texture of the red cylinder"}
  green: {value: [60, 150, 165], unit: hsv, why: "green cylinder, real mean H57 S118 V135"}
  green_std: {value: [3.0, 11, 10], unit: hsv, why: "real texture of the green cylinder"}
  blue: {value: [97, 190, 165], unit: hsv,
      why: "blue cylinder, centre of the task's blue threshold (no real frame)"}
  blue_std: {value: [1.5, 15, 12], unit: hsv, why: "as the other cylinders"}
  floor: {value: [109, 22, 123], unit: hsv, why: "grey lab floor, real mean"}
  floor_std: {value: [10, 8, 12], unit: hsv,
      why: "speckled floor; the real std (H30 S19 V27) includes lighting gradients across the
      frame"}
  room_wall: {value: [100, 12, 185], unit: hsv, why: "light grey arena walls"}
  room_wall_std: {value: [10, 5, 8], unit: hsv,
      why: "the grey room walls are plain paint: a faint texture, like the real ones"}
  background: {value: [20, 30, 140], unit: hsv, why: "the lab beyond the arena: dull, unsaturated"}
  background_std: {value: [20, 15, 30], unit: hsv,
      why: "the lab beyond the arena is clutter: a strong texture of no colour band"}
  # The lab around the arena (world files' clutter: colours by these names): measured on the
  # real frames where they show, else the plain colour of the thing.
  metal: {value: [110, 25, 45], unit: hsv, why: "dark steel chair and table legs"}
  metal_std: {value: [10, 8, 8], unit: hsv, why: "brushed steel: a faint texture"}
  chair_red: {value: [3, 205, 150], unit: hsv,
      why: "red plastic chair seats: inside the task's red band, as the real ones are"}
  chair_red_std: {value: [2.0, 25, 30], unit: hsv, why: "the real red pixels, chairs included"}
  wood_orange: {value: [12, 150, 170], unit: hsv, why: "orange lacquered wooden chairs"}
  wood_orange_std: {value: [2.0, 18, 20], unit: hsv,
      why: "the grain of lacquered wood varies a few levels"}
  wood_brown: {value: [15, 120, 110], unit: hsv, why: "brown wood and chipboard, mid reflectors"}
  wood_brown_std: {value: [2.5, 18, 18], unit: hsv,
      why: "the grain of plain wood varies a few levels"}
  table_red: {value: [2, 190, 140], unit: hsv, why: "the red edge band of the lab tables"}
  table_red_std: {value: [1.5, 20, 20], unit: hsv, why: "as the chair seats"}
  table_yellow: {value: [27, 170, 190], unit: hsv,
      why: "a yellow table edge: inside the garage's yellow band"}
  table_yellow_std: {value: [1.7, 15, 17], unit: hsv, why: "as the garage paint"}
  denim: {value: [105, 150, 120], unit: hsv,
      why: "blue jeans: a blue near the task's blue band (H 92-103)"}
  denim_std: {value: [3.0, 25, 25], unit: hsv, why: "woven cloth, folds and shadows"}
  shirt: {value: [0, 10, 200], unit: hsv, why: "a light shirt: no colour band, as most clothes"}
  shirt_std: {value: [10, 8, 20], unit: hsv, why: "folds of cloth shade it unevenly"}
  skin: {value: [10, 90, 190], unit: hsv, why: "a face and hands"}
  skin_std: {value: [2.0, 15, 15], unit: hsv, why: "shading of a face"}
  tape_yellow: {value: [26, 200, 200], unit: hsv,
      why: "a yellow measuring tape: inside the garage's yellow band"}
  tape_yellow_std: {value: [1.5, 12, 15], unit: hsv, why: "a glossy painted blade"}
  chipboard: {value: [16, 110, 150], unit: hsv,
      why: "brown chipboard panels stand against the lab walls"}
  chipboard_std: {value: [3.0, 25, 25], unit: hsv, why: "pressed chips: a coarse texture"}
  cardboard: {value: [17, 130, 160], unit: hsv, why: "cardboard boxes stand round the arena"}
  cardboard_std: {value: [2.0, 15, 15], unit: hsv, why: "corrugated card is unevenly brown"}
  robot_dark: {value: [110, 20, 40], unit: hsv, why: "a Kobuki base and its plates"}
  robot_dark_std: {value: [10, 8, 6], unit: hsv, why: "matte plastic shows little texture"}
  white: {value: [0, 5, 225], unit: hsv, why: "printed markers, doors, radiators"}
  white_std: {value: [10, 4, 10], unit: hsv, why: "white paint shows little texture"}
  custom_std: {value: [2.0, 15, 15], unit: hsv,
      why: "the texture of a colour a world file gives as an HSV triple: as most paints"}
  texture_reference_jitter: {value: 4.0, unit: hsv,
      why: "the world format's default colour_jitter; the std values above are for this amplitude
      and scale with it"}

# World generator (franklin worlds generate) and its solvability check (robot/sim/solvability.py).
# The generator follows the task's rules only; it knows nothing of the mission's strategy.
generator:
  grid_resolution: {value: 0.01, unit: m,
      why: "cell size of the solvability check: a parked robot has 6 cm each side, so 1 cm cells
      resolve the way in between the pillars"}
  clearance_margin: {value: 0.005, unit: m,
      why: "the robot's disc is this much larger in the check: a way that passes with less than this
      gap is a touch, not a pass"}
  room_margin: {value: 1.2, unit: m,
      why: "room walls stand this far beyond the outermost object: the task sets no walls, so they
      are kept out of the way"}
  tight_room_margin: {value: [0.25, 0.6], unit: m,
      why: "a tight room (--tight-room): each wall stands this far beyond the outermost object's
      edge, drawn wall by wall, as the lab's walls and furniture close round its arena"}
  tight_room_clearance: {value: 0.05, unit: m,
      why: "a tight room is kept only where the robot reaches the entrance this far from
      everything it passes, and parks: walls that close are a test of avoiding them, not of
      squeezing past"}
  tight_room_draws: {min: 1, max: 1000, value: 20, unit: count,
      why: "draws of a tight room's walls round one arena before the arena is thrown away: a
      wall that closes a way for the robot is drawn again, and few arenas need more than two"}
  v1_distance: {value: [0.8, 2.5], unit: m,
      why: "variant 1: entrance distance from the robot, near enough that the pillars are big in the
      image"}
  v1_facing: {value: 45.0, unit: deg,
      why: "variant 1: the entrance faces the robot within this angle, so both pillars show"}
  v1_image_margin: {value: 20.0, unit: px,
      why: "variant 1: both pillars at least this far inside the image, so neither is cut by its
      edge"}
  v2_distance: {value: [0.8, 3.0], unit: m,
      why: "variants 2 and 3: garage centre distance from the robot: an arena a few metres across"}
  v3_obstacles: {value: [2, 6], unit: count,
      why: "variant 3: number of obstacles; the task sets none, six fill a 3 m arena"}
  obstacle_garage_gap: {value: 0.5, unit: m,
      why: "task rule: obstacles stand at least this far from the garage's outer footprint"}
  obstacle_robot_gap: {value: 0.45, unit: m,
      why: "obstacle centre to robot centre at the start: the robot is set down in a clear spot, and
      the D435 sees nothing nearer than 0.2 m"}
  obstacles_between: {min: 0.0, max: 1.0, value: 0.4, unit: ratio,
      why: "variant 3 puts obstacles between the robot and the garage: this share is drawn near the
      straight line from one to the other"}
  between_band: {min: 0.0, max: 2.0, value: 0.4, unit: m,
      why: "half-width of the band round that line: wider than the robot, so some stand beside the
      straight way, some on it"}
  obstacles_near_garage: {min: 0.0, max: 1.0, value: 0.3, unit: ratio,
      why: "this share is drawn close round the garage, at the rule's limit: in front of the
      entrance and on its axis too"}
  near_garage_band: {min: 0.0, max: 2.0, value: 0.4, unit: m,
      why: "those stand from 0.5 m to 0.5 m plus this from the garage"}
  obstacle_spread: {min: 0.0, max: 5.0, value: 1.0, unit: m,
      why: "the rest anywhere in the box round the robot and the garage, this much beyond both"}
  attempts: {value: 2000, unit: count,
      why: "draws per world before the generator gives up and says so"}

# Generated clutter (franklin worlds generate --clutter N, robot/sim/clutter_generator.py): a
# lab around the arena, drawn from what real lab frames show, task colours included on purpose.
clutter_generator:
  kinds: {value: [chair, table, person, tape, box, robot], unit: name,
      why: "the things real lab frames show around the arena"}
  kind_weights: {value: [0.25, 0.12, 0.2, 0.15, 0.18, 0.1], unit: ratio,
      why: "how often each kind is drawn: chairs and people most, as in the real frames"}
  outside_share: {min: 0.0, max: 1.0, value: 0.4, unit: ratio,
      why: "this share of the items that stand stands outside the room's walls, seen over them;
      the rest inside, at the edge"}
  outside_band: {value: [0.1, 1.0], unit: m,
      why: "an item outside stands this far beyond the wall: chairs and people at the arena's
      boundary"}
  edge_band: {min: 0.05, max: 2.0, value: 0.5, unit: m,
      why: "an item inside stands within this of a wall: furniture pushed to the arena's edge"}
  item_gap: {min: 0.0, max: 2.0, value: 0.1, unit: m,
      why: "items' footprints keep this far apart: two chairs do not stand inside each other"}
  tape_length: {value: [0.5, 2.0], unit: m, why: "a tape pulled out across the floor"}
  tape_object_gap: {min: 0.0, max: 2.0, value: 0.1, unit: m,
      why: "a tape lies this far from the garage and the cylinders: under them it would be hidden"}
  box_size: {value: [0.15, 0.03, 0.1, 0.8, 0.6, 0.9], unit: m,
      why: "a box or board: length, width, height from the first three up to the last three; a
      board is thin and tall"}
  chair_colours: {value: [chair_red, wood_orange, wood_brown, red, blue, green], unit: name,
      why: "red plastic and wooden chairs, and the task's colours on purpose"}
  table_edges: {value: [table_red, table_yellow, wood_brown, red], unit: name,
      why: "red and yellow table edges, as in the lab"}
  person_legs: {value: [denim, denim, blue, metal], unit: name,
      why: "jeans mostly, some in the task's blue, some dark"}
  person_bodies: {value: [shirt, red, green, blue, white, denim], unit: name,
      why: "clothes of any colour"}
  tape_colours: {value: [tape_yellow, yellow, red, white], unit: name,
      why: "a yellow measuring tape, the garage's yellow on purpose, and marking tapes"}
  box_colours: {value: [cardboard, chipboard, red, green, blue, white], unit: name,
      why: "cardboard and chipboard, and the task's colours on purpose"}
  colour_temperature: {value: [5500.0, 8000.0], unit: K,
      why: "the light of a lab day, from yellowish to bluish, as the real frames vary"}
  gradient: {value: [0.0, 0.08], unit: ratio/m,
      why: "a gentle light gradient across the floor: up to a quarter darker across a 3 m arena"}
  attempts: {min: 1, max: 10000, value: 200, unit: count,
      why: "draws of one item's place, and of a whole clutter that keeps the arena solvable"}

# Generated walkers (franklin worlds generate --people N, robot/sim/people_generator.py):
# classmates who cross the arena and who stop beside the garage to watch.
people_generator:
  watcher_share: {min: 0.0, max: 1.0, value: 0.4, unit: ratio,
      why: "this share of the walkers walks up to the garage and stops beside it to watch; the
      rest cross the arena"}
  cross_at: {value: [0.25, 0.8], unit: ratio,
      why: "a crossing walker crosses the line from the robot's start to the entrance at this
      share of its length: anywhere on the robot's likely way, not on the start itself"}
  cross_angle: {min: 0.0, max: 90.0, value: 35.0, unit: deg,
      why: "they cross it square to it, give or take this: people walk across a room, not
      along a robot's line"}
  cross_reach: {value: [1.0, 2.5], unit: m,
      why: "they set off and end this far either side of the crossing point: across a 3 m
      arena, cut short by the room's walls"}
  watch_distance: {value: [0.6, 1.1], unit: m,
      why: "a watcher stops this far from the entrance's centre: close enough to watch, not
      leaning on the garage"}
  watch_side: {value: [50.0, 110.0], unit: deg,
      why: "they stop this far round from the garage's axis, on either side: beside the
      entrance, where a watcher stands, not in the lane in front of it"}
  watch_walk: {value: [1.5, 3.0], unit: m,
      why: "a watcher walks this far to get there, from the room's far side"}
  speed: {value: [0.6, 1.4], unit: m/s,
      why: "a walker's speed, from a stroll to a brisk walk: adults walk about 1.3 m/s"}
  start: {value: [0.0, 25.0], unit: s,
      why: "they set off this long after the start button: within the first half of a
      mission, so that they meet the robot searching, approaching or parking"}
  repeat_share: {min: 0.0, max: 1.0, value: 0.5, unit: ratio,
      why: "this share of the crossing walkers walks back and forth until the run ends; the
      rest stay at the far end"}
  wall_gap: {min: 0.0, max: 1.0, value: 0.25, unit: m,
      why: "a path keeps this far inside the room's walls: a body's half width and a hand"}
  min_path: {min: 0.1, max: 5.0, value: 0.5, unit: m,
      why: "a path cut short at a tight room's walls is kept only this long or longer: a
      walker of a step or two is not crossing the room"}
  attempts: {min: 1, max: 10000, value: 200, unit: count,
      why: "draws of one walker's path, and of a whole crowd that keeps the arena solvable"}

# The benchmark (franklin bench).
bench:
  published_subpixel_rms: {min: 0.0, max: 1.0, value: 0.08, unit: px,
      why: "the D435's subpixel RMS in Intel's depth tuning guide, on a well-lit textured wall: what
      franklin perf depth holds the model's spatial noise to"}
  depth_probe_gap: {min: 0.0, max: 1.0, value: 0.25, unit: m,
      why: "a point counts as between the cylinder and the board when it is this far from both:
      seven times the noise at 3 m, so the board's own noise never counts"}
  scheduler_timeout: {min: 1.0, max: 600.0, value: 10.0, unit: s,
      why: "a Dask scheduler on the lab's network answers within a second; after this long
      --scheduler names an address where none is running"}
  worker_wait: {min: 1.0, max: 3600.0, value: 60.0, unit: s,
      why: "workers started beside the scheduler join within seconds; a scheduler with none
      after this long is refused rather than waited on forever"}
  lateral_tolerance: {value: 0.03, unit: m,
      why: "a parked run counts as well placed within this of the garage axis: a third of the room
      left on each side"}
  yaw_tolerance: {value: 5.0, unit: deg, why: "and within this of the garage heading"}
  fault_window: {value: [3.0, 25.0], unit: s,
      why: "fault suite: a timed fault starts at a time drawn from this window, from the first
      search to the approach of the entrance (missions park after 20-60 s)"}
  fault_obstacle_fraction: {value: [0.35, 0.65], unit: ratio,
      why: "fault suite: an appearing obstacle stands this far along the straight line from the
      start to the staging point"}
  fault_obstacle_trigger: {value: 0.9, unit: m,
      why: "fault suite: it appears when the robot comes this close, inside the 1.2 m the camera
      sees it from"}
  start_launches: {min: 1, max: 50, value: 5, unit: count,
      why: "perf mission times this many fresh interpreters to the first tick and keeps the
      median: one launch swings by a tenth of a second with the disk cache and the other core"}
  clutter_items: {value: [3, 8], unit: count,
      why: "franklin perf clutter: distractors round each arena, as many as the clutter suite's"}
  clutter_view_range: {value: [0.8, 3.0], unit: m,
      why: "franklin perf clutter: the camera stands this far from the item it turns to, as near
      and as far as the robot sees the arena's edge"}
  clutter_min_pixels: {min: 0, max: 307200, value: 3000, unit: px,
      why: "franklin perf clutter: a frame counts when the clutter fills at least this much of it
      (1 % of the image), so every frame tests something"}
  clutter_pictures: {min: 0, max: 1000, value: 4, unit: frames,
      why: "franklin perf clutter --pictures: the first frames drawn with their verdicts, enough
      to show each kind of rejection in a report"}
  false_halt_distance: {min: 0.0, max: 1.0, value: 0.1, unit: m,
      why: "an emergency-stop halt with nothing real this near any point it reported stopped for
      nothing: the points of a real object lie on it to within the depth noise and the odometry's
      drift over a few seconds"}
  halt_views: {min: 0, max: 100, value: 2, unit: views,
      why: "the stop's reports in views this few apart are one halt: it reports each tick it
      holds the robot back"}
  layer_distance_bins: {min: 2, max: 1000, value: 31, unit: cm,
      why: "result.json counts the depth layer's cells by their distance to a real surface in
      whole centimetres up to 30, the last bin holding the farther ones"}
  phantom_distance: {min: 0.0, max: 1.0, value: 0.1, unit: m,
      why: "a map obstacle farther than this from every real cylinder is a phantom: a real one is
      mapped within a few centimetres"}
  trail_reach: {min: 0.0, max: 1.0, value: 0.3, unit: m,
      why: "a map cell or obstacle within this of a walker's path, and farther than
      phantom_distance from every static thing, is what the walker left behind: legs and body
      reach 0.14 m from the path's line, the map's cells and the cloud's noise a little more"}
  trajectory_step: {value: 0.2, unit: s,
      why: "failed runs keep their trajectory at this spacing for the failure plot"}
