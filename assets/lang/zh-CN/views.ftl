# views: zh-CN
# 视图上方的工具栏、曲线图列、指标表、机械臂视图的图例。

## 顶栏：播放控制
views-play = 播放
views-pause = 暂停
views-play-hover = 空格键
views-step = 单步
views-step-hover = 前进一个控制周期（右方向键）
views-reset = 重置
views-reset-hover = 回到 t = 0（退格键）
views-reset-embed-hover = 回到 t = 0
views-speed = 速度
views-speed-hover = ] 加倍，[ 减半
views-run-to-end = 运行到 { $horizon } s
views-run-to-end-hover = 以最快速度仿真到指标时域的终点
views-full-app-link-hover = 以此配置打开完整应用
views-dismiss = 关闭

## 顶栏：读数
views-readout = t = { $time } s   { $factor }x 实时   { $fps } 帧/s   应用 { $app } ms（最大 { $max }）
views-readout-recording = 正在录制片段：实时视图暂停等待
views-readout-hover =
    仿真时间；实测实时因子；每秒帧数（最近 60 帧间隔的中位数）；应用自身每帧的 CPU 时间，含仿真（最近 60 帧的中位数与最大值；曲面细分、绘制和 GPU 的耗时另计）

## 课程菜单
views-lessons = 课程
views-lesson-does-not-check = { $title }（未通过检查）
views-lesson-loading = { $title }（加载中…）
views-record-lesson = 录制课程…
views-record-lesson-hover = 在应用中编写课程：每个步骤都会保存你给出的设置、视图和文字
views-open-lesson-file = 打开课程文件…
views-open-lesson-file-hover = 课程的 JSON 文件（assets/lesson.schema.json）；将其拖放到窗口上也可打开

## 保存 PNG
views-save-png = 保存 PNG
views-save-png-hover = 用于讲义的图片：带坐标轴标签、单位和图例的曲线图，范围为其所显示的时间窗口

## 录制（片段）
views-record = 录制
views-record-hover = 从当前时刻起录制机械臂与曲线图的 GIF 动画，逐帧精确：第 k 帧显示 t0 + k / fps
views-record-nothing-shown = 未显示机械臂视图或曲线图
views-recording-progress = 正在录制 { $frame }/{ $frames }
views-record-cancel = 取消
views-record-duration = 时长
views-record-fps = 每秒帧数
views-record-frames = { $count } 帧
views-record-start = 开始录制

## 窄屏上的面板
views-sheet-controls = 控制面板
views-sheet-lesson = 课程
views-sheet-menu = 菜单
views-sheet-hide = 隐藏
views-sheet-hide-hover = 返回视图

## 机械臂视图
views-arm-view = 机械臂视图
views-arm-splitter = 机械臂视图宽度（拖动或使用方向键）
views-follow = 跟随
views-follow-hover = 工具会跟随你放置的目标：拖动黄色圆盘，或在视图获得焦点时按住 W A S D（3D 中还有 Q E）。各运行会在其上重新开始；关闭时：恢复之前的参考轨迹
views-robot-shape = 机器人外形
views-robot-shape-hover = 根据 URDF 绘制机器人的网格（机械臂为穿过其中的细线）；关闭时：胶囊体
views-path-moved = 工具路径移动了 ({ $x }, { $y }, { $z }) m
views-arm-legend-push = Ctrl 拖动（Cmd 拖动）或长按机械臂：推动它
views-arm-legend-follow = 黄色：跟随的目标（拖动其圆盘，或按 W A S D Q E：工具移向该处）
views-arm-legend-path = 黄色：工具路径（拖动其圆盘可移动路径）
views-arm-legend-scrubbed = 回看：t = { $time } s（当前 { $now } s）   虚影：期望位姿{ $path }
views-arm-legend-time = t = { $time } s   虚影：期望位姿{ $path }
views-arm-legend-time-zoom = t = { $time } s   虚影：期望位姿{ $path }   拖动：平移，滚轮或双指捏合：缩放
views-arm-legend-turn = 拖动：旋转，Shift 拖动或双指：平移，滚轮或捏合：缩放
views-arm-legend-pinned = 淡色机械臂：已固定的设计 { $designs }

## 曲线图列
views-plots-menu = 曲线图
views-plots-menu-hover = 此列绘制哪些曲线图
views-plots-menu-disabled-hover = 课程步骤已选定曲线图；关闭课程后即可自行选择
views-plots-scrolling = 滚动
views-plots-window = 窗口
views-plots-full-history = 完整历史
views-plots-joint = 关节 { $joint }（{ $style }）
views-plots-joint-note = 关节 { $joint } { $style }
views-plots-only-joint-1 = 仅关节 1
views-plots-all-joints = 所有关节
views-plots-smooth = 平滑
views-plots-smooth-hover = 抗锯齿线条、填充面板和填充的曲线图背景。页面或窗口没有 GPU 时（如 SwiftShader 这类软件渲染器）默认关闭：在那里它们占用每帧的大部分时间，关闭后帧率约提高到三倍
views-plots-scrubbed-time = 回看时刻
views-plot-caption = { $title }（{ $unit }）
views-line-solid = 实线
views-line-dashed = 虚线
views-line-dotted = 点线
views-line-short-dashes = 短虚线
views-line-sparse-dots = 稀疏点线
views-line-long-dashes = 长虚线
views-line-dense-dots = 密集点线

## 时间轴
views-timeline-time = 时间
views-timeline-time-hover = 回看保存的历史（或在任一曲线图上拖动）：曲线图标出该时刻，机械臂视图显示该瞬间，“从此分叉”则让所有运行从该处重新开始
views-timeline-fork = 从此分叉
views-timeline-fork-hover = 在所有运行中回到此时刻，并以当前增益从该处继续；此前的历史会保留
views-timeline-live = 实时
views-timeline-live-hover = 回到最新时刻
views-timeline-hint = 拖动时间滑块或曲线图以回看历史

## 指标表
views-metrics-per-joint = 按关节，关节 1 在最上
views-metrics-per-shown-joint = 按关节：关节 { $joints }（与曲线图所示一致）
views-metrics-over = [0, { $horizon } s] 内的指标；{ $which }
views-metrics-over-partial = [0, { $horizon } s] 内的指标（部分结果：尚未到达时域终点）；{ $which }
views-metrics-controller = 控制器
views-metrics-cost = 开销
views-metrics-cost-hover = 本次运行每仿真一秒所耗的墙钟时间（毫秒），在此处步进时于本机、本浏览器中测得，自运行（重新）开始时起计
views-metrics-versus = 对比 { $design }
views-metrics-versus-hover = 固定的设计“{ $design }”在 t = { $time } s 时；每个单元格：其数值，随后是实时运行相对它的变化（绿色：更好，红色：更差，按最差关节判断）
views-metrics-l2-held = 成立，B/J_s { $margin }
views-metrics-l2-not-held = 不成立
views-metrics-path-warning = 路径：{ $warning }
views-metrics-diverged = { $controller }：{ $divergence }——此运行已停止；其余运行继续

## 论文的论断
views-claims-intro = 论文的论断（第 { $section } 节）与本次运行对照{ $differs }。成立：从论文曲线图读出的数值或比值（~x）与之相差不超过 { $slack } 倍（偏大或偏小均可）；论文给出的界（<= x）按原文陈述判断；“ours”表示论文未给出数值时由我们设定的阈值；观测器的占比（> 1：观测器有帮助，< 1：有代价）不是论断。本模型是自洽的模型（见左侧面板中的“{ controls-section-faithfulness }”）：某一论断不成立时，论文的数值并不能由该模型得出。
views-claims-differs = （当前配置与论文数值所对应的预设不同）
views-claims-claim = 论断
views-claims-expected = 预期
views-claims-measured = 实测
views-claims-verdict = 结论
views-claims-table = 论文的论断与实测数值对照
views-claims-assumes = 假设 { $assumes }
views-claims-so-far = { $verdict }（目前）
views-claims-baseline = 与基准控制器的比较假设 { $gains }。
views-verdict-held = 成立
views-verdict-not-held = 不成立
views-verdict-not-measured = 未测量
views-verdict-reference = 仅供参考
views-metrics-table = 各运行的指标

## The paper's claims by id (src/app/lang/messages.rs).
claim-pd-overshoot = PD 超调约 0.1 rad（max |e|）
claim-smc-overshoot = SMC 超调约 0.03 rad（max |e|）
claim-proposed-overshoot = 所提方法超调约 0.01 rad（max |e|）
claim-proposed-vs-pd = 所提方法比 PD 精确 10 倍（max |e|）
claim-proposed-vs-smc = 所提方法比 SMC 精确 3.3 倍（max |e|）
claim-proposed-precision = 所提方法稳态精度 5e-5 rad（2 s 后的 max |e|）
claim-share-e-after-2s = 观测器的占比（无观测器的 L2 / 所提方法）：2 s 后的 max |e|
claim-share-e = 观测器的占比（无观测器的 L2 / 所提方法）：max |e|
claim-torque-bound = 所提方法稳态力矩幅值在 10 N m 以内
claim-torque-vs-pd = 所提方法稳态力矩幅值为 PD 的 1/5
claim-torque-vs-smc = 所提方法稳态力矩幅值为 SMC 的 1/40
claim-smc-e-joint-1 = SMC 关节 1 最大位置误差：0.125 rad
claim-smc-e-joint-2 = SMC 关节 2 最大位置误差：0.1155 rad
claim-proposed-e-joint-1 = 所提方法关节 1 最大位置误差：6e-3 rad
claim-proposed-e-joint-2 = 所提方法关节 2 最大位置误差：9.5e-3 rad
claim-e-vs-smc-joint-1 = 位置误差为 SMC 的 1/20，关节 1
claim-e-vs-smc-joint-2 = 位置误差为 SMC 的 1/11，关节 2
claim-smc-de-joint-1 = SMC 在 0.15 s 后的速度误差，关节 1：0.6 rad/s
claim-smc-de-joint-2 = SMC 在 0.15 s 后的速度误差，关节 2：0.65 rad/s
claim-proposed-de = 所提方法在 0.15 s 后的速度误差：0.07 rad/s
claim-share-de = 观测器的占比（无观测器的 L2 / 所提方法）：0.15 s 后的 max |e'|
claim-de-vs-smc-joint-1 = 速度误差为 SMC 的 1/8.57，关节 1
claim-de-vs-smc-joint-2 = 速度误差为 SMC 的 1/9.57，关节 2
claim-observer-vs-conventional = 自适应观测器比传统观测器精确 4 倍（RMS d_hat - d）
claim-peak-torque-vs-smc = 峰值力矩为 SMC 的 1/6
claim-smooth-control = 控制平滑：SMC 的抖振指数 / 所提方法的（论文未给出数值）
claim-expected-ours = ours: >= { $at_least }
claim-baselines = { $gains }（我们设定：论文未给出）
claim-baseline-pd = PD Kp = { $kp } N m/rad，Kd = { $kd } N m s/rad
claim-baseline-smc-layer = SMC K = { $k } N m，边界层 { $layer } rad/s
claim-baseline-smc-exact = SMC K = { $k } N m，精确 sgn
