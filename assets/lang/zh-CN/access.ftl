# access: zh-CN
# The views in words for a screen reader, the keys sheet, and the page's accessibility overlay.

## The views described (views/describe.rs); numbers come formatted

access-describe-arm = t = { $time } s。{ $runs }。
access-describe-arm-run = { $controller }：q = { $angles } rad，在关节 { $joint } 处距参考轨迹 { $error } rad
access-describe-stopped = { $controller }：已停止（在 t = { $time } s 发散：{ $reason }）
access-describe-no-run = 尚无运行。
# Between the runs' sentences.
access-describe-sentence-separator = 。
access-describe-plot = 单位：{ $unit }，t = { $time } s。{ $runs }。
access-describe-plot-empty = t = { $time } s 时，没有绘制任何曲线。
access-describe-no-line = 尚无曲线。
access-describe-plot-run = { $controller }：{ $values }
# Between one run's values.
access-describe-value-separator = ；
access-describe-value = { $value }，{ $trend }
access-describe-named-value = { $what } { $value }，{ $trend }
access-describe-joint = 关节 { $joint }
# A plot's line (d, d_hat, a script's signal) at a joint.
access-describe-line-joint = { $line } 关节 { $joint }
access-describe-rising = 上升
access-describe-falling = 下降
access-describe-steady = 平稳

## The key map (keys.rs): what each key does

access-key-play = 播放或暂停
access-key-step = 前进一个控制周期
access-key-reset = 回到 t = 0
access-key-faster = 速度加倍
access-key-slower = 速度减半
access-key-escape-app = 取消正在录制的片段，否则关闭最后打开的窗口
access-key-escape-text = 取消正在录制的片段（并离开文本框）
access-key-sheet = 本按键表
access-key-target-up = 将跟随的目标点上移
access-key-target-down = 将跟随的目标点下移
access-key-target-left = 将跟随的目标点左移
access-key-target-right = 将跟随的目标点右移
access-key-target-nearer = 将跟随的目标点移近（3D）
access-key-target-farther = 将跟随的目标点移远（3D）

## The keys sheet (workbench/keys_sheet.rs)

access-key-name-space = 空格键
access-key-name-right = 右方向键
access-key-name-backspace = 退格键
access-key-name-escape = Esc
access-keys-free = 无焦点时（或焦点在机械臂视图上）
access-keys-app = 文本框之外的任何位置
access-keys-arm-view = 焦点在机械臂视图上时（点击视图，或用 Tab 移到视图）
access-keys-text = 在文本框中
access-keys-widgets = 控件自身的按键
access-keys-tab = Tab、Shift+Tab
access-keys-tab-does = 按布局顺序移到下一个或上一个控件
access-keys-press = Enter、空格键
access-keys-press-does = 按下获得焦点的按钮，勾选获得焦点的复选框
access-keys-step = 左方向键、右方向键
access-keys-step-does = 将获得焦点的滑块移动一步
access-keys-page = Page Up、Page Down
access-keys-page-does = 将获得焦点的滑块移动其行程的十分之一
access-keys-ends = Home、End
access-keys-ends-does = 将获得焦点的滑块移到两端
access-keys-escape = Esc
access-keys-escape-does = 离开文本框或控制律编辑器（编辑器中 Tab 用于缩进）；关闭菜单
access-keys-apply = Ctrl+Enter
access-keys-apply-does = 应用编辑器中的控制律
access-keys-arrows = 方向键
access-keys-arrows-does = 在机械臂视图中：视图获得焦点时，方向键不作为应用的快捷键

## The page's overlay (access/dom.rs, access/mirror.rs)

# The landmark holding the page's accessible elements.
access-landmark = fuzzyarm 实验室
# eframe's hidden text input, until a field is focused.
access-text-agent = 当前焦点字段的文本输入
# What a live region says of a named value.
access-live-named-value = { $name }：{ $value }

## The arm view's turn, zoom and push; a plot's keys
access-key-turn-left = 视图向左旋转（平面机械臂则平移）
access-key-turn-right = 视图向右旋转（平面机械臂则平移）
access-key-turn-up = 视图向上旋转（平面机械臂则平移）
access-key-turn-down = 视图向下旋转（平面机械臂则平移）
access-key-zoom-in = 放大
access-key-zoom-out = 缩小
access-key-push-up = 按住时向上推第一个运行的末端工具
access-key-push-down = 按住时向下推第一个运行的末端工具
access-key-push-left = 按住时向左推第一个运行的末端工具
access-key-push-right = 按住时向右推第一个运行的末端工具
access-keys-plot = 左、右、Home、End
access-keys-plot-does = 曲线图获得焦点时：按窗口的百分之一向后或向前回看，跳到窗口起点，回到实时
