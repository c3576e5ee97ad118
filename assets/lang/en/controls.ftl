# controls: en
controls-language = Language
controls-language-hover = the language of the app's words; a link with #lang=en, #lang=es or #lang=zh-CN opens in it

## Sections of the left panel

controls-section-controllers = Controllers
controls-section-gains = Gains
controls-section-observer = Observer
controls-section-plant = Plant
controls-section-simulation = Simulation
controls-section-designs = Designs (pin and compare)
controls-section-configuration = Configuration (JSON, CSV)
controls-section-display = Display
controls-section-faithfulness = Where this departs from the printed paper

## Display

controls-ui-scale = UI scale
controls-ui-scale-hover = the size of everything drawn (natively also Ctrl + and Ctrl -)
controls-high-contrast = high contrast
controls-high-contrast-hover = white on black, a frame around every control, yellow on the focused one
controls-sound = hear the tracking error
controls-sound-hover = a note whose pitch follows the largest joint error of one run: { $low_pitch } Hz at { $low_error } rad or less to { $high_pitch } Hz at { $high_error } rad or more, on a log scale
controls-sound-refused = no sound: { $reason }
controls-heard-run = heard run
controls-heard-none = none
controls-volume = volume

## Sliders of the table of tunable fields

controls-no-row = { $path }: no row in the table
controls-joints-differ = { $name }, joint 1 (joints differ; scales all)

## Where the simulator departs from the printed paper

controls-faithfulness-sliding = Eq. 6 prints s = e' + c e'. With that, s would not contain the position error; the law is built on s = e' + c e, and so is this simulator.
controls-faithfulness-square = Eqs. 15-16 write beta^2 where lambda^2 completes the square: the gain on s is 1/(2 lambda^2) + 1/2, and the L2 bound under the metrics uses lambda^2.
controls-faithfulness-inertia = The printed nominal inertia matrix M0 is not positive definite (at q2 = pi its determinant is negative), so no arm has it. This arm is the consistent one behind the printed constants: two uniform rods, 2/3 and 4/3 kg, 1.5 m, gravity scaled to 1.
controls-faithfulness-coriolis = The printed Coriolis matrix does not belong to the printed M. Here C comes from M's Christoffel symbols, so M' - 2C is skew-symmetric, as the stability proof needs.
controls-faithfulness-gains = The paper gives no gains for PD and sliding mode: Kp = 100, Kd = 20 and K = 50 N m are ours, and every comparison with them says so.
controls-faithfulness-urdf = On a robot from a URDF (ur5, panda) the wrist is a hundred times lighter than the shoulder, and the paper's -k s would be held back by it. There the term on s is weighted by inertia, -k M0 s / lambda_min(M0): every joint closes as fast as the lightest, and the L2 bound holds with the same lambda (while the arm is no lighter than the lambda_min(M0) found on a grid of its configurations). The paper's presets keep -k s.

## Preset and controllers

controls-preset = Preset
controls-preset-custom = (custom)
controls-controllers-restart = (changing the set restarts from t = 0)

## Gains

controls-sliding-gain = gain on s: { $gain }
controls-inertia-weighting = weight the term on s by inertia
controls-inertia-weighting-hover = -k M0(q) s / lambda_min(M0) instead of the paper's -k s: every joint closes at the rate of the lightest, and the L2 bound holds with the same lambda while the arm stays no lighter than lambda_min(M0) found on a grid. For arms whose joints' inertias differ a hundredfold (the URDF presets use it).

## Observer

controls-rules = rules: { $proposed } per joint (proposed), { $conventional } (conventional, m^{ $exponent })
controls-rules-too-many = too many
controls-rules-over = above the limit of { $limit }: the conventional controller cannot run
controls-observer-inputs = inputs
controls-observer-inputs-paper = (e, s) paper
controls-modification = robust modification
controls-modification-hover = beyond the paper: bounds the observer's weights, which Eq. 13 lets drift (Ioannou and Sun)
controls-modification-none = none (the paper's)
controls-modification-sigma = sigma
controls-modification-e = e-modification
controls-modification-projection = projection
controls-modification-dead-zone = dead-zone
controls-modification-radius = radius of each joint's weights
controls-modification-width = no adaptation while |s| <=

## Simulation

controls-control-steps = = { $steps } steps of dt
controls-evaluation = controller evaluated
controls-evaluation-sampled = sampled (ZOH)
controls-evaluation-continuous = every RK4 stage
controls-simulation-restart = (these restart from t = 0)

## Designs (pin and compare)

controls-pin = Pin
controls-pin-hover = keep the current configuration as a design: its runs are simulated beside the live ones and drawn as ghosts, and the metrics compare with it
controls-no-design = no design pinned
controls-copy-link = Copy link with designs
controls-copy-link-hover = a link to this page with the configuration and every pinned design in it (the address bar keeps the configuration only)
controls-design-show = show
controls-design-show-hover = draw its traces and arms as ghosts
controls-design-name-hover = the design's name, in the legend and the metrics
controls-design-compare = compare
controls-design-compare-hover = the metrics table shows this design beside the live runs
controls-design-export-hover = export its configuration
controls-design-remove = remove
controls-design-name = design { $number }
controls-design-unnamed = (unnamed)
controls-designs-left-out = pinned designs left out, their configuration no longer valid: { $designs }

## Configuration in and out (JSON, CSV)

controls-export-json = Export JSON
controls-export-json-hover = the current configuration, in the schema of assets/config.schema.json
controls-import = Import JSON or URDF…
controls-import-hover = a configuration (.json), or a robot (.urdf): a new configuration for that arm, with defaults argued from it. Or drop either file on the window
controls-export-csv = Export CSV
controls-export-csv-hover = the recorded signals of every run
controls-copy-json = Copy JSON
controls-show-current = Show current
controls-apply-text = Apply text
controls-apply-text-hover = import the JSON in the box below
controls-paste-hint = paste a configuration here, then Apply text
controls-rejected = { $origin } was rejected; nothing changed:
controls-own-friction = plus each joint's own friction (a log's fit): Coulomb { $coulomb } N m; payload { $payload } kg
