# teaching: en

## The lesson panel
teaching-no-lesson = No lesson open: choose one from the Lessons menu, or add &lesson=NAME to the link ({ $names }).
teaching-step-of = Step { $step } of { $count }: { $title }
teaching-previous = Previous
teaching-next = Next
teaching-reset-step = Reset step
teaching-reset-step-hover = the step's own settings again, from t = 0
teaching-close = Close
teaching-rejected-fix = Fix the file (fuzzyarm lesson check FILE lists the same) and open it again.
teaching-dismiss = Dismiss
teaching-look-at = Look at: { $views }
teaching-open-observer = Open Inside the observer

## A step's goal
teaching-goal = Goal
teaching-condition-holds = holds
teaching-condition-fails = fails
teaching-condition-waits = waits
teaching-run-to-end = Run to end
teaching-run-to-end-hover = simulate to the end of the horizon as fast as the machine can
teaching-show-me = Show me
teaching-show-me-hover = restart the step with changes that meet the goal
teaching-goal-met = Goal met
teaching-goal-not-met = Not met (judged at t = { $at } s)
teaching-goal-waiting = Judged at t = { $at } s (now { $now } s); the values so far:

## A step's prediction
teaching-predict = Predict
teaching-predict-waiting = The runs wait at t = 0 for your answer.
teaching-predicted = You predicted: { $choice }.
teaching-predict-measured-at = Measured at t = { $at } s (now { $now } s).
teaching-run-to-answer = Run to the answer
teaching-predict-not-measured = Not measured: { $problem }
teaching-predict-right = Right.
teaching-predict-measured = Measured: { $answer }.
teaching-predict-commit = Predict
teaching-direction-larger = larger
teaching-direction-smaller = smaller
teaching-direction-same = about the same

## The Lessons menu
teaching-menu-loading = on its way from the site
teaching-menu-broken = this lesson does not check: open it to see why

## Recording a lesson
teaching-record-intro = Set the app up as the lesson should start, then start recording. Each step keeps the settings changed since the step before, the views shown, a text, and optionally a goal.
teaching-record-start = Start recording here
teaching-record-lesson-title = lesson title
teaching-record-summary = summary
teaching-record-steps = { $count } steps recorded
teaching-record-remove-last = Remove the last
teaching-record-solution-intro = Now change the settings until they meet the goal, and record them: they are what "Show me" applies.
teaching-record-solution = Record the solution
teaching-record-solution-done = solution recorded
teaching-record-step-done = step recorded
teaching-record-export = Export lesson (JSON)
teaching-record-discard = Discard
teaching-record-step-heading = Step { $step }
teaching-record-title = title
teaching-record-text-hint = what the step asks the class to look at or do
teaching-record-no-changes = no settings changed since the step before
teaching-record-keeps = keeps: { $changes }
teaching-record-highlight = highlight:
teaching-record-goal = a goal on a live metric
teaching-record-threshold-hover = the threshold; type it
teaching-record-goal-text-label = goal text
teaching-record-goal-text = Bring { $controller }'s { $metric } { $comparison } { $threshold }.
teaching-record-solution-first = record the last step's solution first
teaching-record-needs-text = the step needs a title and a text
teaching-record-no-step = no step recorded
teaching-record-solution-empty = change the settings so they meet the goal, then record them
teaching-record-no-goal = the last step has no goal

## The course page (#lms-origin=)
teaching-course-bad-origin = #lms-origin={ $origin }: not an origin (http:// or https://, a host, a port at most); the page tells no course page
teaching-course-unread-origin = #lms-origin={ $origin }: not an origin the browser reads
teaching-course-no-window = no window
teaching-course-no-parent = no parent window
teaching-course-no-frame = #lms-origin={ $origin }: the page is not in a frame, so no course page hears it
teaching-course-unheard = the course page cannot be heard: { $error }
