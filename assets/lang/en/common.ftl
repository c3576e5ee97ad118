# Words shared by every part of the app: the controllers' names and the tunable fields'
# (the core's table: `fuzzyarm parameters`). Math symbols stay as they are.

## Controllers (legends, tables, check boxes)
controller-pd = PD + gravity
controller-smc = sliding mode
controller-l2 = L2 robust, no observer
controller-proposed = L2 + adaptive fuzzy (per joint)
controller-conventional = L2 + conventional fuzzy
controller-script = your script

## Tunable fields: a slider's name and its hover text

field-control-c-name = c (sliding slope)
field-control-c-help = s = e' + c e (Eq. 6; the printed Eq. 6 reads c e', a misprint: with c e' the sliding variable would not contain the position error). Used by SMC and the L2 laws.
field-control-observer-beta-name = beta (adaptation)
field-control-observer-beta-help = Eq. 13: w' = -beta s phi (sign as printed; it cancels the cross term of V)
field-control-l2-lambda-name = lambda (L2 level)
field-control-l2-lambda-help = Eq. 12: the gain on s is 1/(2 lambda^2) + 1/2. The printed Eqs. 15-16 square beta where lambda^2 completes the square; the bound shown under the metrics uses lambda^2.
field-control-smc-k-name = K (SMC)
field-control-smc-k-help = the paper gives no SMC gain; 50 N m is ours
field-control-smc-boundary-layer-name = SMC boundary layer
field-control-smc-boundary-layer-help = 0 = exact sgn(s); otherwise sat(s / width)
field-control-pd-kp-name = Kp (PD)
field-control-pd-kp-help = PD's stiffness, per joint; the paper gives no PD gains: 100 N m/rad is ours
field-control-pd-kd-name = Kd (PD)
field-control-pd-kd-help = PD's damping, per joint; the paper gives no PD gains: 20 N m s/rad is ours
field-control-observer-memberships-name = membership functions per input
field-control-observer-memberships-help = the fuzzy observer's membership functions per input: m^2 rules per joint for the proposed observer, m^(2n) for the conventional one; changing it restarts from t = 0
field-control-observer-width-factor-name = membership width
field-control-observer-width-factor-help = each Gaussian membership function's width as a multiple of the centres' spacing (1: width = spacing)
field-plant-friction-coulomb-name = Coulomb friction
field-plant-friction-coulomb-help = d = F sgn(q') per joint (paper section 4.2: 30 N m); applies live
field-plant-mass-scale-name = mass and inertia scale
field-plant-mass-scale-help = true link masses and inertias relative to the controller's model; restarts
field-simulation-dt-name = dt
field-simulation-dt-help = the fixed RK4 step; the control period is a whole number of them; restarts
field-simulation-control-period-name = control period
field-simulation-control-period-help = how often the sampled controller runs, a whole number of dt (zero-order hold in between); restarts
field-simulation-horizon-name = metrics horizon
field-simulation-horizon-help = the length of a run and of the metrics' window; restarts

## Plots (the core's table): a menu's short name, and what it shows

plot-error-label = position error e
plot-error-title = position error e
plot-velocity-label = velocity error e'
plot-velocity-title = velocity error e'
plot-torque-label = torque tau
plot-torque-title = torque tau
plot-disturbance-label = disturbance
plot-disturbance-title = disturbance: estimate d_hat against true d
plot-bound-label = L2 bound
plot-bound-title = L2 bound of Eq. 12: J_s(t) = int |s|^2 dt, solid, <= B(t) = lambda^2 int |d|^2 dt + s(0)'M0 s(0), dashed; log scale
plot-sliding-label = sliding variable s
plot-sliding-title = sliding variable s = e' + c e
plot-script-label = script signals
plot-script-title = the scripted law's signals (signals in what fn control returns)

## Metrics (the core's table): a row's label, a narrow column's title, what it measures

metric-max-abs-e-label = max |e|
metric-max-abs-e-column = max |e|
metric-max-abs-e-about = the largest position error over [0, horizon]
metric-max-abs-de-after-settle-label = max |e'| after settle
metric-max-abs-de-after-settle-column = max |e'| settled
metric-max-abs-de-after-settle-about = the largest velocity error after the settle time
metric-rms-e-label = RMS e
metric-rms-e-column = RMS e
metric-rms-e-about = the root mean square of the position error over [0, horizon]
metric-max-abs-e-after-2s-label = max |e| after 2 s
metric-max-abs-e-after-2s-column = max |e| > 2 s
metric-max-abs-e-after-2s-about = steady precision: the largest position error after 2 s
metric-peak-abs-tau-label = peak |tau|
metric-peak-abs-tau-column = peak |tau|
metric-peak-abs-tau-about = the largest applied torque over [0, horizon]
metric-tau-pp-after-2s-label = tau p-p after 2 s
metric-tau-pp-after-2s-column = tau p-p > 2 s
metric-tau-pp-after-2s-about = the torque's peak-to-peak range after 2 s
metric-chattering-index-label = chattering
metric-chattering-index-column = chattering
metric-chattering-index-about = the total variation of the torque per second of simulated time
metric-max-abs-tau-rate-label = max |tau'|
metric-max-abs-tau-rate-column = max |tau'|
metric-max-abs-tau-rate-about = the torque's largest change from one integration step to the next, per second
metric-rms-dhat-error-after-1s-label = RMS d_hat - d after 1 s
metric-rms-dhat-error-after-1s-column = RMS d_hat - d
metric-rms-dhat-error-after-1s-about = how far the observer's estimate is from the true disturbance, RMS after 1 s
metric-l2-margin-label = L2 margin B / J_s
metric-l2-margin-column = L2 bound J_s <= B
metric-l2-margin-about = The L2 law of Eq. 12 guarantees J_s(t) = int_0^t |s|^2 dt <= B(t) = lambda^2 int_0^t |eps|^2 dt + 2 V(0), with V = 1/2 s'M0 s + |W - W*|^2 / (2 beta). The ideal weights W* are unknown: W* = 0 is always admissible, so eps = d (the true total disturbance against the nominal model) and, with W(0) = 0, 2 V(0) = s(0)' M0(q(0)) s(0). B/J_s says how conservative the bound is. The proof covers the continuous-time law; sampled control can break it at a large control period, and then this says NOT held. (The printed Eqs. 15-16 write beta^2 where lambda^2 completes the square.)

## Tunable fields: a picker's or an axis's short label, with the unit

field-control-c-label = c, 1/s
field-control-observer-beta-label = beta
field-control-l2-lambda-label = lambda
field-control-smc-k-label = K (SMC), N m
field-control-smc-boundary-layer-label = boundary layer, rad/s
field-control-pd-kp-label = Kp, N m/rad
field-control-pd-kd-label = Kd, N m s/rad
field-control-observer-memberships-label = memberships m
field-control-observer-width-factor-label = membership width
field-plant-friction-coulomb-label = Coulomb friction, N m
field-plant-mass-scale-label = mass mismatch (scale)
field-simulation-dt-label = dt, s
field-simulation-control-period-label = control period, s
field-simulation-horizon-label = metrics horizon, s

## The law editor's templates

template-pd-label = PD + gravity
template-computed-torque-label = computed torque with PID
template-sliding-mode-label = sliding mode
template-l2-label = the paper's L2 law

## The views a lesson points at (a plot is named by its label)

view-arm = arm view
view-metrics = metrics table
view-observer = inside the observer
view-lesson = lesson panel

## The shipped presets' descriptions (shown under the preset while the configuration is it)

preset-panda-description = Franka Emika Panda (URDF of example-robot-data), fingers locked: the seven arm joints on cosines about the ready pose, Coulomb friction 4.35 N m on the large joints and 0.6 N m on the wrist, 1 kHz control. Gains argued from the arm (README, "Your own robot"); the conventional observer's 5^14 rules are beyond the limit.
preset-paper-friction-description = Paper section 4.2: as paper-nominal with Coulomb friction d = 30 sgn(q') on both joints.
preset-paper-mismatch-description = Friction of section 4.2 plus a 20% heavier plant than the controller's nominal model (all link masses and inertias x 1.2). The paper gives no figures for this case.
preset-paper-nominal-description = Paper section 4.1: two-link arm (two uniform rods, |g| = 1), q1d = q2d = sin t from rest, no disturbance, the paper's gains c = 20, beta = 800, lambda = 0.03.
preset-three-link-description = Three uniform rods (2, 1.5, 1 kg; 1, 0.8, 0.6 m) under full gravity 9.81 m/s^2, phase-shifted sines, Coulomb friction 10 N m. Not from the paper: shows the method beyond two links.
preset-ur5-circle-description = Universal Robots UR5: the origin of tool0 on a circle of 0.1 m radius, one turn in 4 s, in the vertical plane x = 0.5 m in front of the robot, centred at (0.5, 0.11, 0.43) m, starting at its top and turning right-handed about +x; the tool's orientation held as at the ready pose. The joints' reference comes from damped least-squares inverse kinematics; plant and gains as the ur5 preset.
preset-ur5-description = Universal Robots UR5 (URDF of example-robot-data): every joint on a cosine of 0.5 rad about the elbow-up ready pose, Coulomb friction 7.5 N m on the large joints and 1.4 N m on the wrist, 1 kHz control. Gains argued from the arm (README, "Your own robot"); the conventional observer's 5^12 rules are beyond the limit.
