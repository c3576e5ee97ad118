# lab: zh-CN
# 实验室：顶栏关于运行、文件、图片和片段的提示，以及它报告的错误。核心给出的细节（配置的字段错误、
# 构建失败的原因）作为变量嵌入，保持英文。

## 运行

lab-list-separator = 、
lab-restarted = 已从 t = 0 重新开始：{ $reasons }
lab-restart-schema-version = 模式版本已更改
lab-restart-controllers = 控制器组合已更改
lab-restart-script = 脚本已更改
lab-restart-arm = 机械臂已更改
lab-restart-memberships = 隶属函数数量已更改
lab-restart-observer-inputs = 观测器的输入已更改
lab-restart-plant-mismatch = 被控对象失配已更改
lab-restart-external-torque = 外部力矩已更改
lab-restart-trajectory = 轨迹已更改
lab-restart-initial-state = 初始状态已更改
lab-restart-simulation = 仿真设置已更改
lab-forked = 已在 t = { $time } s 处分叉：之前的历史予以保留
lab-follow-no-link = 该机械臂没有可用于跟随目标的连杆
lab-follow-on = 跟随模式：拖动黄色圆盘，或在视图获得焦点时按住 W A S D（3D 中还有 Q E）；工具末端会朝那里移动
lab-copied-link = 已复制包含配置和已固定设计的链接
lab-design-tuned = 整定后 { $number }
lab-design-before-tune = 整定前 { $number }

## 文件

lab-imported = 已导入“{ $origin }”
lab-opened-robot = 已打开机器人 { $origin }
lab-opened-robot-locked = 已打开机器人 { $origin }，并固定关节 { $joints }（arm.locked_joints）
lab-origin-pasted = 粘贴的文本
lab-origin-course = 课程页面的配置
lab-read-not-zip = 不是可读取的 zip：{ $error }
lab-read-zip-entry = { $zip } 中的 { $path }：{ $error }
lab-read-zip-no-robot = 该 zip 中没有机器人（.urdf）
lab-read-not-utf8 = 该文件不是 UTF-8 文本
lab-read-folder-no-robot = 该文件夹的顶层没有机器人（.urdf）
lab-pick-configuration = fuzzyarm 配置或 URDF 机器人
lab-pick-lesson = fuzzyarm 课程
lab-pick-log = 记录的日志
lab-fetch-refused = 浏览器拒绝了该请求
lab-fetch-no-window = 没有浏览器窗口
lab-fetch-not-http = 应答不是 HTTP 响应
lab-fetch-not-text = 应答不是文本

## 机器人的外形

lab-shape-capsules = 机器人以胶囊体绘制：在其 { $count } 个网格中，{ $problems }。请将它们拖放到应用上（或拖放包含 URDF 及其网格的 zip）
lab-shape-missing = { $count } 个缺失（{ $files }）
lab-shape-unreadable = { $count } 个无法读取（{ $files }）
lab-shape-and = ；
lab-shape-skipped = 机器人的外形省略了其 { $count } 个可视元素：{ $visuals }

## 图片和片段

lab-picture-target-window = 整个窗口
lab-picture-target-views = 机械臂和曲线图
lab-picture-target-arm = 机械臂视图
lab-picture-saved = 已保存 { $file }（{ $width } x { $height } 像素）
lab-picture-of-window = 窗口
lab-picture-of-views = 视图
lab-picture-of-arm = 机械臂
lab-picture-of-plot = 曲线图“{ $plot }”
lab-clip-saved = 已保存 { $file }：{ $frames } 帧，{ $details }
lab-clip-details = t = { $first } 至 { $last } s，{ $size } 像素，录制耗时 { $wall } s
lab-clip-saved-stopped = { $saved }（运行已在 t = { $time } s 停止：片段到此结束）
lab-recording-cancelled = 录制已取消：未保存任何内容

## 错误

lab-problems = { $count } 个问题
lab-error-rejected = 未导入“{ $origin }”（{ $problems }）；配置未改变
lab-error-restore-url = 无法恢复 URL 中的配置：{ $error }
lab-error-restore = 无法恢复“{ $origin }”：{ $error }
lab-error-read = 无法读取 { $origin }：{ $reason }
lab-error-build = 无法构建运行：{ $error }
lab-error-preset-unknown = 没有名为“{ $name }”的预设；现有预设：{ $presets }
lab-error-preset-invalid = 预设“{ $name }”无效（构建缺陷）：{ $error }
lab-error-fork = 未分叉：{ $error }
lab-error-fork-restart = 未分叉：分叉须保持运行的结构；{ $reasons }，需要从 t = 0 重新开始
lab-error-fork-history = 未分叉：t = { $time } s 不在保留的历史范围内（{ $from } 至 { $to } s）
lab-error-embed-unknown = #embed：未知视图“{ $name }”；可用视图为 { $views }；显示整个应用
lab-error-embed-empty = #embed：未指定视图；可用视图为 { $views }；显示整个应用
lab-error-lang = #lang={ $tag }：可用语言为 en、es 和 zh-CN；页面保持为 { $lang }
lab-error-sweep = 未加载该扫描图单元的设置：{ $reason }
lab-error-start = “{ $window }”未能启动：{ $reason }
lab-error-awaiting-prediction = 请先回答课程的问题：运行正在等待你的预测
lab-error-download = 下载失败：{ $step }
lab-error-lesson-unknown = 没有名为“{ $name }”的课程；现有课程：{ $lessons }
lab-error-lesson-invalid = 课程无效：{ $errors }
lab-error-lesson-step = 课程“{ $name }”只有步骤 1 至 { $steps }；没有步骤 { $step }
lab-error-lesson-bad-step = #lesson：步骤“{ $step }”不是步骤编号（1、2、……）
lab-error-lesson-rejected = 未打开课程 { $origin }（{ $problems }）；没有任何改变
lab-error-lesson-fetch = 无法获取课程 { $url }：{ $reason }
lab-error-lesson-enter = 课程“{ $name }”，步骤 { $step }：{ $text }
lab-error-picture-not-shown = 未生成{ $target }的图片：它没有显示
lab-error-picture-encode = 无法将图片编码为 PNG：{ $error }
lab-error-picture-none = 未生成{ $target }的图片：渲染器没有给出图像；请重试
lab-error-clip-seconds = 无法录制片段：时长（秒）必须在 (0, { $longest }] 内，实际为 { $got }
lab-error-clip-fps = 无法录制片段：fps 必须是 5、10、20、25、50 之一（GIF 每帧时长须为百分之一秒的整数倍），实际为 { $got }
lab-error-clip-one-frame = 无法录制片段：时长至少为一帧（1 / fps = { $frame } s），实际为 { $got }
lab-error-clip-nothing-shown = 无法录制片段：既没有显示机械臂视图，也没有显示曲线图
lab-error-clip-recording = 正在录制片段：运行将等待它保存或取消
lab-error-clip-picture = 无法录制片段：正在截取图片；请在图片保存后再录制
lab-error-clip-stopped = 无法录制片段：所有运行都已在 t = { $time } s 停止（见指标表）；请先重置
lab-error-clip-moved = 片段已停止：运行在录制之外发生了推进；未保存任何内容
lab-error-clip-no-picture = 片段已停止：渲染器没有给出第 { $frame } 帧的图像（已请求 6 次）；未保存任何内容
lab-error-clip-too-large = 无法录制片段：{ $width } x { $height } 像素超出了 GIF 的容量（每边最多 65535）
lab-error-clip-encode = 无法将片段编码为 GIF：{ $error }

## The core's messages (src/app/lang/messages.rs).
lab-problem-not-finite = 必须是有限数，实际为 { $got }
lab-problem-range = 必须在 { $range } 内，实际为 { $got }
lab-problem-per-joint = 必须有 { $joints } 项（每个关节一项），实际为 { $got } 项
lab-problem-span = 必须为 [下限, 上限] 且下限 < 上限，实际为 [{ $low }, { $high }]
lab-error-arm = 机械臂：{ $errors }
lab-diverged = 在 t = { $time } s 发散：{ $reason }
lab-breach-torque = 关节 { $joint } 的力矩不是有限数
lab-breach-mass-matrix = 被控对象的质量矩阵不是正定的
lab-breach-position = 关节 { $joint } 的位置不是有限数
lab-breach-velocity = 关节 { $joint } 的速度不是有限数
lab-breach-velocity-bound = 关节 { $joint } 的速度为 { $velocity } rad/s，超出 { $bound } rad/s 的上限（simulation.max_velocity）
lab-step-control-period = 控制周期
lab-step-beyond = { $name } = { $step } s 超过了稳定极限 { $limit } s（最快闭环速率 { $rate } 1/s，最小惯量 { $inertia } kg m^2）：预计此运行会发散
lab-step-near = { $name } = { $step } s 距稳定极限 { $limit } s 不到 20%（最快速率 { $rate } 1/s）
lab-chatter-note = 精确的 sgn(s) 没有线性速率；采样后会抖振，s 的幅值约为 K Ts / lambda_min(M) = { $amplitude } rad/s
