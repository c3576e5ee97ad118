# workbench: en
# The workbench's windows: the sweep map, the auto-tune, the robustness runs, the observer's
# inside and your law. Ids (controllers, metrics, paths, statistics) and math stay as they are.

## The windows' titles (the window and the top bar) and the top bar's hover texts

workbench-window-sweep-map = Sweep map
workbench-window-sweep-map-hover = a metric over a grid of two parameters, computed in the background
workbench-window-auto-tune = Auto-tune
workbench-window-auto-tune-hover = minimise a metric over chosen gains, under limits on others
workbench-window-robustness = Robustness
workbench-window-robustness-hover = every controller on sampled plants: the envelopes of e and tau, a metric's spread, the worst plant
workbench-window-inside-the-observer = Inside the observer
workbench-window-inside-the-observer-hover = inside the fuzzy observer: memberships, weights, d_hat's strongest rules, V(t); follows the scrubbed time
workbench-window-your-law = Your law
workbench-window-your-law-hover = write a control law in Rhai and run it beside the others, as '{ $script }'
workbench-window-record-a-lesson = Record a lesson
workbench-window-keys = Keys

## The jobs' Start buttons, Cancel, and how a job stands

workbench-sweep-start = Compute map
workbench-sweep-start-hover = one run per cell over the horizon, in the background: natively on threads, in the browser on Web Workers (every core while paused), or in a slice of every frame where there are none
workbench-tune-start = Tune
workbench-tune-start-hover = Nelder-Mead from the live configuration; a run that diverges or breaks a limit is infeasible and pushed back from
workbench-robust-start = Run the plants
workbench-robust-start-hover = every ticked controller on the nominal plant and on each sampled one, over the horizon, in the background: natively on threads, in the browser on Web Workers, or in a slice of every frame where there are none
workbench-cancel = Cancel
workbench-state-computing = computing
workbench-state-running = running
workbench-state-tuning = tuning
workbench-state-checking = tuned, checking
workbench-state-cancelled = cancelled
workbench-state-stopped = stopped
workbench-state-done = done
# A progress bar: "done: 6 / 6 runs, 0.4 s on threads".
workbench-progress-runs = { $state }: { $done } / { $total } runs, { $seconds } s on { $runner }
workbench-progress-points = { $state }: { $done } / { $total } points, { $seconds } s on { $runner }
workbench-runner-threads = threads
workbench-runner-workers =
    { $count ->
        [one] { $count } worker
       *[other] { $count } workers
    }
workbench-runner-frames = this page's frames
workbench-no-workers-hover = README, "The web build": the page's workers and what happens without them

## The forms' shared words

workbench-controller = controller
workbench-metric = metric
workbench-plants = plants
workbench-seed = seed
workbench-joint = joint
workbench-log = log
workbench-range-from = from{" "}
workbench-range-to = to{" "}

## The tunable fields' short labels with their units (the pickers, the map's axes)


## The sweep map

workbench-sweep-same-parameters = choose two different parameters
workbench-sweep-runs-of = { $count } runs of { $horizon } s
workbench-sweep-no-map = no map yet
workbench-sweep-loaded = loaded the map's cell: { $x } = { $x_value }, { $y } = { $y_value }
workbench-sweep-not-live = { $controller } is not among the live runs: the map still runs it on this configuration
workbench-sweep-log-hover = cells evenly spaced on a logarithmic scale (a positive range)
workbench-sweep-cells-suffix = {" "}cells
workbench-sweep-no-workers = No batch workers ({ $why }): the map is computed in a slice of each frame, slower.
workbench-sweep-stopped-incomplete = the sweep's threads stopped before the map was complete
workbench-map-legend = crossed grey: diverged   white ring: the step-size predictor rejects it   dark: not measured or not valid
workbench-map-not-computed = not computed yet
workbench-map-unmeasured = { $controller } does not measure this metric
workbench-map-diverged = diverged at t = { $time } s: { $reason }
workbench-map-invalid = not a valid setting: { $message }
workbench-map-peak-tau = peak |tau| = { $peak } N m
workbench-map-rejected = the step-size predictor rejects this setting
workbench-map-click = click: load this setting into the live runs

## The auto-tune

workbench-tune-no-parameter = choose at least one parameter
workbench-tune-points-at-most = points at most
workbench-tune-runs-at-most = runs at most
workbench-tune-minimise = minimise the worst joint's
workbench-tune-subject-to = subject to, on every joint:
workbench-tune-over-ranges = over (ranges searched):
workbench-tune-robust = over uncertain plants
workbench-tune-robust-hover = every point runs on the same sampled plants: the cost is a statistic of theirs, and the limits hold on every plant
workbench-tune-statistic = statistic
workbench-tune-corners = corners
workbench-tune-corners-hover = the uniform box's corners among the plants, where an effect that grows with a parameter is at its worst
workbench-tune-remove = remove
workbench-tune-add-limit = add a limit
workbench-tune-stopped = the tuning stopped unexpectedly
# After the cost's id: " (max over 5 plants)".
workbench-tune-over-plants = {" "}({ $statistic } over { $count } plants)
workbench-tune-best = best { $cost }{ $over } = { $best } (start { $start }, { $ratio }x lower)
workbench-tune-at-edge = at the edge of its range: { $fields } (a wider range may find better)
workbench-tune-none-feasible = no feasible setting yet (start { $cost } = { $start })
workbench-tune-evaluating-start = evaluating the start
workbench-tune-apply-pin = Apply and pin
workbench-tune-apply-pin-hover = pin the starting configuration and the tuned one as designs, compared, and run the tuned one live
workbench-tune-applied = applied the tuned setting ({ $ratio }x lower { $cost }), compared with the start
workbench-tune-fresh-plants = { $count } fresh plants (seed { $seed })
workbench-tune-checking = checking the start and the best on { $plants }
workbench-tune-check-failed = the check on { $plants } failed: { $why }
workbench-tune-fresh-compared = start { $start }, best { $best } ({ $ratio }x lower)
workbench-tune-fresh-outcomes = start { $start }, best { $best }
workbench-tune-fresh-result = on { $plants }: worst { $cost } { $compared }, checked in { $seconds } s on { $runner }
workbench-tune-fresh-held = every limit held on every fresh plant
workbench-tune-fresh-fails = the best fails on { $failed } of { $samples } fresh plants: { $why }
workbench-tune-diverged = diverged ({ $reason })
workbench-tune-not-measured = not measured

## The robustness runs

workbench-robust-no-controller = tick a controller the live runs have
workbench-robust-no-runs = no runs yet
workbench-robust-fields = uncertain plant fields, one per line (LOW..HIGH uniform, MEAN~SD normal):
workbench-robust-fields-hover = the fields: { $fields }
workbench-robust-envelope-error = position error of joint { $joint } over { $plants } plants: min-max and 5-95% bands, the nominal plant's run as a line
workbench-robust-envelope-torque = torque of joint { $joint } over { $plants } plants: min-max and 5-95% bands, the nominal plant's run as a line
workbench-robust-table-maximises = { $metric } over the plants (worst joint), and the plant that maximises it:
workbench-robust-table-minimises = { $metric } over the plants (worst joint), and the plant that minimises it:
workbench-robust-min = min
workbench-robust-max = max
workbench-robust-diverged = diverged
workbench-robust-load = load plant { $plant }
workbench-robust-load-hover = run this plant live: the configuration that reproduces it
workbench-robust-loaded = loaded the worst plant of { $controller } for { $metric }: plant { $plant } of seed { $seed }

## Inside the observer

workbench-observer-none = no law with an observer runs: add L2 + adaptive fuzzy or conventional
workbench-observer-at-snapshot = at t = { $at } s, the snapshot at or before the scrubbed { $scrubbed } s (one every { $every } s)
workbench-observer-live = live, t = { $time } s
workbench-observer-no-state = no observer state kept for this time
workbench-observer-summary = { $when }; { $rules } rules per joint, beta = { $beta }, |W| = { $norm }
workbench-observer-joint = joint { $joint }
# One rule's share of d_hat: its contribution = its weight x its activation.
workbench-observer-rule = rule ({ $row }, { $column }): { $contribution } = { $weight } x { $activation }
workbench-observer-strongest = the { $strongest } strongest give { $shown }; the other { $others } rules { $rest }
workbench-observer-beyond-span = {" "}(beyond the span)
workbench-observer-weights-columns = W; columns { $input }
workbench-observer-weights-hover = the weights of the { $rules } rules, rows the first input's memberships, columns the second's; red positive, blue negative, the strongest |w| = { $strongest }; outlined: the most active rule
workbench-observer-conventional = { $count } weights (m^(2n), over every joint's inputs): from { $low } to { $high }
workbench-observer-energy = V(t) = 1/2 s' M s + |W|^2 / (2 beta) (W* taken as 0), 1/2 s' M s with the true plant's M, and 1/2 s' M0 s with the controller's nominal M0
workbench-observer-scrubbed = scrubbed time

## Your law

workbench-law-apply = Apply (Ctrl+Enter)
workbench-law-apply-hover = run this law as '{ $script }' beside the others; every run restarts from t = 0
workbench-law-apply-disabled = the law does not compile: see the marked line
workbench-law-observer = observer beside it (x.dhat)
workbench-law-observer-hover = the per-joint adaptive fuzzy observer runs beside the script and hands it its estimate; the torque is the script's alone
workbench-law-start-from = Start from:
workbench-law-template-hover = replace the text by the template '{ $template }' (you can go back)
workbench-law-back = back to your text
workbench-law-back-hover = the text before the last template
workbench-law-heading = The law, in Rhai: fn control(x) returns the torque
workbench-law-compiles-applied = compiles; this is the law that runs as '{ $script }'
workbench-law-compiles-edited = compiles; edited since it was applied (Apply to run this text)
workbench-law-compiles = compiles; Apply to run it beside the other laws
workbench-law-help = What the law is given, and returns
workbench-law-help-called = fn control(x) is called at every control period (the configuration's).
workbench-law-help-state = x.t, x.dt; x.q, x.dq (measured); x.qd, x.dqd, x.ddqd (reference); x.e = q - qd, x.de, x.s = de + c e;
workbench-law-help-model = x.M, x.C (rows) and x.G: the nominal model at (q, q'); x.gains: the sliders' c, kp, kd, k, boundary_layer, lambda, beta;
workbench-law-help-dhat = x.dhat with the observer beside it; x.state: what the last call returned as state (empty at t = 0).
# $map: the map a law may return, in Rhai.
workbench-law-help-return = Return tau (an array, one number per joint), or { $map }.
# $plot: the plot's name in the plot menu.
workbench-law-help-signals = Up to four signals are drawn in the plot "{ $plot }" (the plot menu) and exported as script_NAME.
workbench-law-help-helpers = Helpers: add(a, b), sub(a, b), scale(k, a), mul(M, v), dot(a, b), norm(a), zeros(n), transpose(M).
workbench-law-help-limit = Each call is limited to 100,000 operations: a law that loops forever stops its run with the reason.

## The recorded log: a real arm's log, its friction fitted, and the plant it makes

workbench-window-recorded-log = Recorded log
workbench-log-open = Open a log…
workbench-log-open-hover = a log a real arm recorded: a plain CSV (t, q1.., optional dq1.., tau1..), UR's RTDE recording, or an MCAP file of sensor_msgs/JointState. Or drop it on the window
workbench-log-fit-again = Fit again on this configuration
workbench-log-fit-again-hover = the residual, the fit and the replayed observer against the live configuration's arm
workbench-log-none = no log yet: open one, or drop a CSV on the window
workbench-log-refused = { $origin } is not read: { $error }
workbench-log-summary = { $origin }: { $format } log, { $joints } joints, { $samples } samples at { $rate } Hz over { $span } s
workbench-log-against = against { $config }'s nominal arm, joints paired { $pairing }
workbench-log-by-name = by name
workbench-log-by-order = by order
workbench-log-table = friction fitted to the log
workbench-log-joint = joint
workbench-log-coulomb = Coulomb
workbench-log-viscous = viscous
workbench-log-offset = offset
workbench-log-samples = samples
workbench-log-rms-left = rms left
workbench-log-payload = payload at the tip: { $mass } kg
workbench-log-clamped-coulomb = { $joint }'s Coulomb friction fitted at { $value } becomes 0 in the plant
workbench-log-clamped-viscous = { $joint }'s viscous friction fitted at { $value } becomes 0 in the plant
workbench-log-clamped-payload = the payload fitted at { $value } kg becomes 0 in the plant
workbench-log-use = Use as plant
workbench-log-use-hover = the plant becomes the log's: this arm, the fitted payload and each joint's fitted friction. The controllers then run against the arm that was recorded
workbench-log-used = the plant is now the one { $origin } describes
workbench-log-plot-joint = joint
workbench-log-residual = r, the residual
workbench-log-dhat = d_hat of { $law }, replayed
workbench-log-friction = the fitted friction
workbench-log-replay-note = d_hat: { $law }'s observer fed the log's positions and velocities against this configuration's reference, adapting as in the run (what it would have estimated, not what the arm's controller did)
workbench-log-method = r = tau − (M0 q'' + C0 q' + G0) on the nominal model, q' and q'' from a quadratic fitted over ±{ $ms } ms about each sample (centred: the filter adds no delay). The friction is fitted where a joint moves one way faster than { $speed } rad/s; ± one standard error
workbench-log-other-arm = the fit was made on another arm: fit again on this configuration before using it as the plant
