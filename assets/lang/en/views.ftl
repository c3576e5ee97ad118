# views: en
# The bars above the views, the plot column, the metrics table, the arm view's legend.

## The top bar: the transport
views-play = Play
views-pause = Pause
views-play-hover = Space
views-step = Step
views-step-hover = one control period (Right arrow)
views-reset = Reset
views-reset-hover = back to t = 0 (Backspace)
views-reset-embed-hover = back to t = 0
views-speed = speed
views-speed-hover = ] doubles, [ halves
views-run-to-end = Run to { $horizon } s
views-run-to-end-hover = simulate to the end of the metrics horizon as fast as possible
views-full-app-link-hover = the whole app on this configuration
views-dismiss = dismiss

## The top bar: the readout
views-readout = t = { $time } s   { $factor }x real time   { $fps } frames/s   app { $app } ms (max { $max })
views-readout-recording = recording a clip: the live view waits
views-readout-hover =
    simulated time; measured real-time factor; frames per second (median interval of the last 60 frames); the app's own CPU time per frame, simulation included (median and max of the last 60 frames; tessellation, painting and the GPU come on top)

## The Lessons menu
views-lessons = Lessons
views-lesson-does-not-check = { $title } (does not check)
views-lesson-loading = { $title } (loading…)
views-record-lesson = Record a lesson…
views-record-lesson-hover = write a lesson in the app: each step keeps the settings, views and text you give it
views-open-lesson-file = Open a lesson file…
views-open-lesson-file-hover = a lesson's JSON (assets/lesson.schema.json); dropping it on the window opens it too

## Save PNG
views-save-png = Save PNG
views-save-png-hover = a picture for a handout: the plots with axis labels, units and a legend, over the time window they show

## Record (a clip)
views-record = Record
views-record-hover = an animated GIF of the arm and the plots from the current time, frame-exact: frame k shows t0 + k / fps
views-record-nothing-shown = no arm view or plot is shown
views-recording-progress = recording { $frame }/{ $frames }
views-record-cancel = Cancel
views-record-duration = duration
views-record-fps = frames per second
views-record-frames = { $count } frames
views-record-start = Start recording

## A narrow screen's sheets
views-sheet-controls = Controls
views-sheet-lesson = Lesson
views-sheet-menu = Menu
views-sheet-hide = Hide
views-sheet-hide-hover = back to the views

## The arm view
views-arm-view = arm view
views-arm-splitter = arm view width (drag, or arrow keys)
views-follow = follow
views-follow-hover = The tool leads where you put its target: drag the yellow disc, or hold W A S D (and Q E in 3-D) with the view in focus. The runs restart on it; off: the reference before
views-robot-shape = robot's shape
views-robot-shape-hover = Draw the robot's meshes from its URDF (the arms are thin lines through them); off: capsules
views-path-moved = the tool's path moved by ({ $x }, { $y }, { $z }) m
views-arm-legend-push = ctrl-drag (cmd-drag) or long-press an arm: push it
views-arm-legend-follow = yellow: the followed target (drag its disc, or W A S D Q E: the tool leads there)
views-arm-legend-path = yellow: the tool's path (drag its disc to move it)
views-arm-legend-scrubbed = scrubbed: t = { $time } s (now { $now } s)   ghost: desired pose{ $path }
views-arm-legend-time = t = { $time } s   ghost: desired pose{ $path }
views-arm-legend-time-zoom = t = { $time } s   ghost: desired pose{ $path }   drag: pan, scroll or pinch: zoom
views-arm-legend-turn = drag: turn, shift-drag or two fingers: pan, wheel or pinch: zoom
views-arm-legend-pinned = faint arms: pinned { $designs }

## The plot column
views-plots-menu = plots
views-plots-menu-hover = which plots the column draws
views-plots-menu-disabled-hover = the lesson's step chooses the plots; close it to choose
views-plots-scrolling = scrolling
views-plots-window = window
views-plots-full-history = full history
views-plots-joint = joint { $joint } ({ $style })
views-plots-joint-note = joint { $joint } { $style }
views-plots-only-joint-1 = only joint 1
views-plots-all-joints = all joints
views-plots-smooth = smooth
views-plots-smooth-hover = anti-aliased lines, filled panels and filled plot backgrounds. Off by default when the page or the window has no GPU (a software renderer such as SwiftShader): there they take most of each frame, and turning them off about triples the frame rate
views-plots-scrubbed-time = scrubbed time
views-plot-caption = { $title } ({ $unit })
views-line-solid = solid
views-line-dashed = dashed
views-line-dotted = dotted
views-line-short-dashes = short dashes
views-line-sparse-dots = sparse dots
views-line-long-dashes = long dashes
views-line-dense-dots = dense dots

## The timeline
views-timeline-time = time
views-timeline-time-hover = scrub the kept history (or drag on any plot): the plots mark the time, the arm view shows that instant, and Fork here restarts every run from there
views-timeline-fork = Fork here
views-timeline-fork-hover = go back to this time in every run and go on from there with the current gains; the history before it is kept
views-timeline-live = Live
views-timeline-live-hover = back to the newest time
views-timeline-hint = drag the time slider or a plot to scrub the history

## The metrics table
views-metrics-per-joint = per joint, joint 1 on top
views-metrics-per-shown-joint = per joint: joints { $joints } (as the plots show)
views-metrics-over = Metrics over [0, { $horizon } s]; { $which }
views-metrics-over-partial = Metrics over [0, { $horizon } s] (partial: the horizon is not reached yet); { $which }
views-metrics-controller = controller
views-metrics-cost = cost
views-metrics-cost-hover = wall-clock milliseconds per simulated second of this run, measured while it is stepped here, on this machine and in this browser, since the run (re)started
views-metrics-versus = vs { $design }
views-metrics-versus-hover = the pinned design '{ $design }' at t = { $time } s; each cell: its value, then the live run's change against it (green: better, red: worse, by the worst joint)
views-metrics-l2-held = held, B/J_s { $margin }
views-metrics-l2-not-held = NOT held
views-metrics-path-warning = path: { $warning }
views-metrics-diverged = { $controller }: { $divergence } — this run stopped; the others go on

## The paper's claims
views-claims-intro = The paper's claims (section { $section }) beside this run{ $differs }. Held: a figure or ratio read off the paper's plots (~x) within a factor { $slack } of it, either way; a bound of the paper's (<= x) as stated; 'ours' marks a threshold of ours where the paper gives no number; the observer's share (> 1: the observer helps, < 1: it costs) is no claim. The model is the consistent one (see '{ controls-section-faithfulness }' in the left panel): where a claim is not held, the paper's figure does not follow from it.
views-claims-differs = {" "}(the configuration differs from the preset the paper's figures refer to)
views-claims-claim = claim
views-claims-expected = expected
views-claims-measured = measured
views-claims-verdict = verdict
views-claims-table = the paper's claims beside the measured figures
views-claims-assumes = assumes { $assumes }
views-claims-so-far = { $verdict } (so far)
views-claims-baseline = Comparisons with a baseline assume { $gains }.
views-verdict-held = held
views-verdict-not-held = not held
views-verdict-not-measured = not measured
views-verdict-reference = for reference
views-metrics-table = the metrics of each run

## The paper's claims by id (src/app/lang/messages.rs): each English is the core's own text.
claim-pd-overshoot = PD overshoot about 0.1 rad (max |e|)
claim-smc-overshoot = SMC overshoot about 0.03 rad (max |e|)
claim-proposed-overshoot = proposed overshoot about 0.01 rad (max |e|)
claim-proposed-vs-pd = proposed 10x more accurate than PD (max |e|)
claim-proposed-vs-smc = proposed 3.3x more accurate than SMC (max |e|)
claim-proposed-precision = proposed steady precision 5e-5 rad (max |e| after 2 s)
claim-share-e-after-2s = observer's share (L2 without observer / proposed): max |e| after 2 s
claim-share-e = observer's share (L2 without observer / proposed): max |e|
claim-torque-bound = proposed steady torque amplitude within 10 N m
claim-torque-vs-pd = proposed steady torque amplitude 1/5 of PD's
claim-torque-vs-smc = proposed steady torque amplitude 1/40 of SMC's
claim-smc-e-joint-1 = SMC max position error joint 1: 0.125 rad
claim-smc-e-joint-2 = SMC max position error joint 2: 0.1155 rad
claim-proposed-e-joint-1 = proposed max position error joint 1: 6e-3 rad
claim-proposed-e-joint-2 = proposed max position error joint 2: 9.5e-3 rad
claim-e-vs-smc-joint-1 = position error 1/20 of SMC's, joint 1
claim-e-vs-smc-joint-2 = position error 1/11 of SMC's, joint 2
claim-smc-de-joint-1 = SMC velocity error after 0.15 s, joint 1: 0.6 rad/s
claim-smc-de-joint-2 = SMC velocity error after 0.15 s, joint 2: 0.65 rad/s
claim-proposed-de = proposed velocity error after 0.15 s: 0.07 rad/s
claim-share-de = observer's share (L2 without observer / proposed): max |e'| > 0.15 s
claim-de-vs-smc-joint-1 = velocity error 8.57x smaller than SMC's, joint 1
claim-de-vs-smc-joint-2 = velocity error 9.57x smaller than SMC's, joint 2
claim-observer-vs-conventional = adaptive observer 4x more accurate than conventional (RMS d_hat - d)
claim-peak-torque-vs-smc = peak torque 6x lower than SMC's
claim-smooth-control = smooth control: SMC's chattering index / proposed's (no number in the paper)
claim-expected-ours = ours: >= { $at_least }
claim-baselines = { $gains } (ours: the paper gives none)
claim-baseline-pd = PD Kp = { $kp } N m/rad, Kd = { $kd } N m s/rad
claim-baseline-smc-layer = SMC K = { $k } N m, boundary layer { $layer } rad/s
claim-baseline-smc-exact = SMC K = { $k } N m, exact sgn
