# access: en
# The views in words for a screen reader, the keys sheet, and the page's accessibility overlay.

## The views described (views/describe.rs); numbers come formatted

access-describe-arm = At t = { $time } s. { $runs }.
access-describe-arm-run = { $controller }: q = { $angles } rad, { $error } rad from the reference at joint { $joint }
access-describe-stopped = { $controller }: stopped (diverged at t = { $time } s: { $reason })
access-describe-no-run = No run yet.
# Between the runs' sentences.
access-describe-sentence-separator = {". "}
access-describe-plot = In { $unit }, at t = { $time } s. { $runs }.
access-describe-plot-empty = At t = { $time } s, no line is drawn.
access-describe-no-line = No line yet.
access-describe-plot-run = { $controller }: { $values }
# Between one run's values.
access-describe-value-separator = {"; "}
access-describe-value = { $value }, { $trend }
access-describe-named-value = { $what } { $value }, { $trend }
access-describe-joint = joint { $joint }
# A plot's line (d, d_hat, a script's signal) at a joint.
access-describe-line-joint = { $line } joint { $joint }
access-describe-rising = rising
access-describe-falling = falling
access-describe-steady = steady

## The key map (keys.rs): what each key does

access-key-play = play or pause
access-key-step = one control period on
access-key-reset = back to t = 0
access-key-faster = twice the speed
access-key-slower = half the speed
access-key-escape-app = cancel a clip being recorded, else close the window opened last
access-key-escape-text = cancel a clip being recorded (and leave the field)
access-key-sheet = this sheet of keys
access-key-target-up = the followed target up
access-key-target-down = the followed target down
access-key-target-left = the followed target left
access-key-target-right = the followed target right
access-key-target-nearer = the followed target nearer (3-D)
access-key-target-farther = the followed target farther (3-D)

## The keys sheet (workbench/keys_sheet.rs)

access-key-name-space = Space
access-key-name-right = Right
access-key-name-backspace = Backspace
access-key-name-escape = Escape
access-keys-free = With nothing in focus (or the arm view)
access-keys-app = Anywhere outside a text field
access-keys-arm-view = With the arm view in focus (click it, or Tab to it)
access-keys-text = In a text field
access-keys-widgets = The controls' own keys
access-keys-tab = Tab, Shift+Tab
access-keys-tab-does = the next or the previous control, in the layout's order
access-keys-press = Enter, Space
access-keys-press-does = press the focused button, tick the focused box
access-keys-step = Left, Right
access-keys-step-does = move the focused slider a step
access-keys-page = Page Up, Page Down
access-keys-page-does = move the focused slider a tenth of its rail
access-keys-ends = Home, End
access-keys-ends-does = the focused slider's ends
access-keys-escape = Escape
access-keys-escape-does = leave a text field or the law editor (where Tab indents); close a menu
access-keys-apply = Ctrl+Enter
access-keys-apply-does = apply the law in the editor
access-keys-arrows = arrows
access-keys-arrows-does = in the arm view, kept from the app's keys while it has the focus

## The page's overlay (access/dom.rs, access/mirror.rs)

# The landmark holding the page's accessible elements.
access-landmark = fuzzyarm lab
# eframe's hidden text input, until a field is focused.
access-text-agent = text entry of the focused field
# What a live region says of a named value.
access-live-named-value = { $name }: { $value }

## The arm view's turn, zoom and push; a plot's keys
access-key-turn-left = turn the view left (a planar arm's moves)
access-key-turn-right = turn the view right (a planar arm's moves)
access-key-turn-up = turn the view up (a planar arm's moves)
access-key-turn-down = turn the view down (a planar arm's moves)
access-key-zoom-in = zoom in
access-key-zoom-out = zoom out
access-key-push-up = push the first run's tool up while held
access-key-push-down = push the first run's tool down while held
access-key-push-left = push the first run's tool left while held
access-key-push-right = push the first run's tool right while held
access-keys-plot = Left, Right, Home, End
access-keys-plot-does = in a focused plot: scrub a hundredth of the window back or on, go to its start, back to the live time
