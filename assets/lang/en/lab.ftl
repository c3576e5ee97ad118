# lab: en
# The lab: what the top bar says of the runs, files, pictures and clips, and the errors it
# reports. The core's details (a configuration's field errors, a build's reasons) come inside
# as variables, in English.

## The runs

# Between the items of a list (restart reasons).
lab-list-separator = {", "}
lab-restarted = restarted from t = 0: { $reasons }
lab-restart-schema-version = the schema version changed
lab-restart-controllers = the controller set changed
lab-restart-script = the script changed
lab-restart-arm = the arm changed
lab-restart-memberships = the membership count changed
lab-restart-observer-inputs = the observer's inputs changed
lab-restart-plant-mismatch = the plant mismatch changed
lab-restart-external-torque = the external torque changed
lab-restart-trajectory = the trajectory changed
lab-restart-initial-state = the initial state changed
lab-restart-simulation = the simulation settings changed
lab-forked = forked at t = { $time } s: the history before it is kept
lab-follow-no-link = this arm has no link to follow a target with
lab-follow-on = follow mode: drag the yellow disc, or hold W A S D (and Q E in 3-D) with the view in focus; the tool leads there
lab-copied-link = copied a link with the configuration and the pinned designs
# The names of the designs Auto-tune pins (the user may rename them).
lab-design-tuned = tuned { $number }
lab-design-before-tune = before tune { $number }

## Files

lab-imported = imported { $origin }
lab-opened-robot = opened the robot { $origin }
lab-opened-robot-locked = opened the robot { $origin }, holding { $joints } still (arm.locked_joints)
lab-origin-pasted = the pasted text
lab-origin-course = the course page's configuration
lab-read-not-zip = not a readable zip: { $error }
lab-read-zip-entry = { $path } in { $zip }: { $error }
lab-read-zip-no-robot = the zip holds no robot (.urdf)
lab-read-not-utf8 = the file is not UTF-8 text
lab-read-folder-no-robot = the folder holds no robot (.urdf) at its top
# The file picker's filter.
lab-pick-configuration = fuzzyarm configuration or URDF robot
lab-pick-lesson = fuzzyarm lesson
lab-pick-log = recorded log
lab-fetch-refused = the browser refused the request
lab-fetch-no-window = no browser window
lab-fetch-not-http = the answer is no HTTP response
lab-fetch-not-text = the answer is not text

## The robot's shape

lab-shape-capsules = the robot is drawn as capsules: of its { $count } meshes, { $problems }. Drop them on the app (or a zip of the URDF and its meshes)
lab-shape-missing = { $count } missing ({ $files })
lab-shape-unreadable = { $count } unreadable ({ $files })
# Between the missing and the unreadable files.
lab-shape-and = {", and "}
lab-shape-skipped = the robot's shape leaves out { $count } of its visuals: { $visuals }

## Pictures and clips

# Save PNG's menu.
lab-picture-target-window = whole window
lab-picture-target-views = arm and plots
lab-picture-target-arm = arm view
lab-picture-saved = saved { $file } ({ $width } x { $height } pixels)
# What a picture is of, after "no picture of the".
lab-picture-of-window = window
lab-picture-of-views = views
lab-picture-of-arm = arm
lab-picture-of-plot = { $plot }
lab-clip-saved = saved { $file }: { $frames } frames, { $details }
lab-clip-details = t = { $first } to { $last } s, { $size } pixels, recorded in { $wall } s
lab-clip-saved-stopped = { $saved } (the runs stopped at t = { $time } s: the clip ends there)
lab-recording-cancelled = recording cancelled: nothing was saved

## Errors

lab-problems =
    { $count ->
        [one] 1 problem
       *[other] { $count } problems
    }
lab-error-rejected = { $origin } was not imported ({ $problems }); the configuration is unchanged
lab-error-restore-url = could not restore the configuration in the URL: { $error }
lab-error-restore = could not restore the { $origin }: { $error }
lab-error-read = could not read { $origin }: { $reason }
# The core's reason the runs could not be built (English).
lab-error-build = { $error }
lab-error-preset-unknown = no preset named '{ $name }'; the presets are: { $presets }
lab-error-preset-invalid = preset '{ $name }' is invalid (a build defect): { $error }
lab-error-fork = no fork: { $error }
lab-error-fork-restart = no fork: a fork keeps the runs' structure; { $reasons } need a restart from t = 0
lab-error-fork-history = no fork: t = { $time } s is outside the kept history ({ $from } to { $to } s)
lab-error-embed-unknown = #embed: unknown view '{ $name }'; the views are { $views }; the whole app is shown
lab-error-embed-empty = #embed: no view named; the views are { $views }; the whole app is shown
lab-error-lang = #lang={ $tag }: the languages are en, es and zh-CN; the page stays in { $lang }
lab-error-sweep = the map's setting was not loaded: { $reason }
lab-error-start = { $window } did not start: { $reason }
lab-error-awaiting-prediction = answer the lesson's question first: the runs wait for your prediction
lab-error-download = download failed: { $step }
lab-error-lesson-unknown = no lesson named '{ $name }'; the lessons are: { $lessons }
# A lesson's field errors, from the core (English).
lab-error-lesson-invalid = { $errors }
lab-error-lesson-step = lesson '{ $name }' has steps 1 to { $steps }; there is no step { $step }
lab-error-lesson-bad-step = #lesson: step '{ $step }' is not a step number (1, 2, ...)
lab-error-lesson-rejected = the lesson { $origin } was not opened ({ $problems }); nothing changed
lab-error-lesson-fetch = could not fetch the lesson { $url }: { $reason }
lab-error-lesson-enter = lesson '{ $name }', step { $step }: { $text }
lab-error-picture-not-shown = no picture of the { $target }: it is not shown
lab-error-picture-encode = the picture could not be encoded as PNG: { $error }
lab-error-picture-none = no picture of the { $target }: the renderer gave none; try again
lab-error-clip-seconds = no clip: seconds must be (0, { $longest }], got { $got }
lab-error-clip-fps = no clip: fps must be one of 5, 10, 20, 25, 50 (a GIF's frame lasts whole hundredths of a second), got { $got }
lab-error-clip-one-frame = no clip: seconds must be at least one frame long (1 / fps = { $frame } s), got { $got }
lab-error-clip-nothing-shown = no clip: neither the arm view nor a plot is shown
lab-error-clip-recording = a clip is being recorded: the runs wait until it is saved or cancelled
lab-error-clip-picture = no clip: a picture is being taken; record once it is saved
lab-error-clip-stopped = no clip: every run stopped at t = { $time } s (see the metrics table); reset first
lab-error-clip-moved = the clip was stopped: the runs moved on outside the recording; nothing was saved
lab-error-clip-no-picture = the clip was stopped: the renderer gave no picture of frame { $frame }, asked for 6 times; nothing was saved
lab-error-clip-too-large = no clip: { $width } x { $height } pixels is more than a GIF holds (65535 a side)
lab-error-clip-encode = the clip could not be encoded as GIF: { $error }

## The core's messages (src/app/lang/messages.rs): each English is the core's own sentence.
lab-problem-not-finite = must be a finite number, got { $got }
lab-problem-range = must be in { $range }, got { $got }
lab-problem-per-joint = must have { $joints } entries (one per joint), got { $got }
lab-problem-span = must be [low, high] with low < high, got [{ $low }, { $high }]
lab-error-arm = arm: { $errors }
lab-diverged = diverged at t = { $time } s: { $reason }
lab-breach-torque = joint { $joint } torque is not finite
lab-breach-mass-matrix = the plant's mass matrix is not positive definite
lab-breach-position = joint { $joint } position is not finite
lab-breach-velocity = joint { $joint } velocity is not finite
lab-breach-velocity-bound = joint { $joint } velocity is { $velocity } rad/s, beyond the { $bound } rad/s bound (simulation.max_velocity)
lab-step-control-period = control period
lab-step-beyond = { $name } = { $step } s exceeds the stability limit { $limit } s for the fastest closed-loop rate { $rate } 1/s (smallest inertia { $inertia } kg m^2): expect the run to diverge
lab-step-near = { $name } = { $step } s is within 20% of the stability limit { $limit } s (fastest rate { $rate } 1/s)
lab-chatter-note = exact sgn(s) has no linear rate; sampled, it chatters with an amplitude in s of about K Ts / lambda_min(M) = { $amplitude } rad/s
