# workbench: zh-CN
# 工作台的窗口：扫描图、自动整定、鲁棒性、观测器内部与你的控制律。标识符与数学符号保持原样。

## 窗口标题（窗口与顶栏）及顶栏的悬停提示

workbench-window-sweep-map = 扫描图
workbench-window-sweep-map-hover = 在两个参数的网格上计算一个指标，在后台完成
workbench-window-auto-tune = 自动整定
workbench-window-auto-tune-hover = 在所选增益上最小化一个指标，同时限制其他指标
workbench-window-robustness = 鲁棒性
workbench-window-robustness-hover = 每个控制器在采样对象上运行：e 与 tau 的包络、指标的分布、最差对象
workbench-window-inside-the-observer = 观测器内部
workbench-window-inside-the-observer-hover = 模糊观测器的内部：隶属函数、权值、d_hat 最强的规则、V(t)；跟随拖动到的时刻
workbench-window-your-law = 你的控制律
workbench-window-your-law-hover = 用 Rhai 编写控制律，并作为“{ $script }”与其他控制律一同运行
workbench-window-record-a-lesson = 录制课程
workbench-window-keys = 快捷键

## 任务的开始按钮、取消，以及任务的状态

workbench-sweep-start = 计算扫描图
workbench-sweep-start-hover = 每个单元格在整个时域上运行一次，在后台完成：本地运行时使用线程，浏览器中使用 Web Worker（暂停时占用所有核心），若没有则在每帧中分出一段时间计算
workbench-tune-start = 整定
workbench-tune-start-hover = 从当前配置出发的 Nelder-Mead 搜索；发散或违反限制的运行视为不可行，搜索会远离它
workbench-robust-start = 运行各对象
workbench-robust-start-hover = 每个勾选的控制器在名义对象和每个采样对象上运行整个时域，在后台完成：本地运行时使用线程，浏览器中使用 Web Worker，若没有则在每帧中分出一段时间计算
workbench-cancel = 取消
workbench-state-computing = 计算中
workbench-state-running = 运行中
workbench-state-tuning = 整定中
workbench-state-checking = 已整定，检验中
workbench-state-cancelled = 已取消
workbench-state-stopped = 已停止
workbench-state-done = 完成
workbench-progress-runs = { $state }：{ $done } / { $total } 次运行，{ $seconds } s（{ $runner }）
workbench-progress-points = { $state }：{ $done } / { $total } 个点，{ $seconds } s（{ $runner }）
workbench-runner-threads = 线程
workbench-runner-workers = { $count } 个 worker
workbench-runner-frames = 本页面的帧
workbench-no-workers-hover = README，“The web build”：页面的 worker，以及没有它们时会怎样

## 表单共用的词

workbench-controller = 控制器
workbench-metric = 指标
workbench-plants = 对象数
workbench-seed = 种子
workbench-joint = 关节
workbench-log = 对数
workbench-range-from = 从{" "}
workbench-range-to = 到{" "}

## 可调字段的简短标签及单位（选择器、扫描图的坐标轴）


## 扫描图

workbench-sweep-same-parameters = 请选择两个不同的参数
workbench-sweep-runs-of = { $count } 次运行，每次 { $horizon } s
workbench-sweep-no-map = 尚无扫描图
workbench-sweep-loaded = 已载入扫描图的单元格：{ $x } = { $x_value }，{ $y } = { $y_value }
workbench-sweep-not-live = { $controller } 不在当前运行之中：扫描图仍会在此配置上运行它
workbench-sweep-log-hover = 单元格在对数刻度上均匀分布（范围须为正）
workbench-sweep-cells-suffix = {" "}个单元格
workbench-sweep-no-workers = 没有批处理 worker（{ $why }）：扫描图在每帧中分出一段时间计算，速度较慢。
workbench-sweep-stopped-incomplete = 扫描的线程在扫描图完成前停止了
workbench-map-legend = 灰色叉号：发散   白色圆环：步长预测器拒绝   深色：未测量或无效
workbench-map-not-computed = 尚未计算
workbench-map-unmeasured = { $controller } 不测量此指标
workbench-map-diverged = 在 t = { $time } s 发散：{ $reason }
workbench-map-invalid = 不是有效的设置：{ $message }
workbench-map-peak-tau = 峰值 |tau| = { $peak } N m
workbench-map-rejected = 步长预测器拒绝此设置
workbench-map-click = 单击：将此设置载入当前运行

## 自动整定

workbench-tune-no-parameter = 请至少选择一个参数
workbench-tune-points-at-most = 最多点数
workbench-tune-runs-at-most = 最多运行次数
workbench-tune-minimise = 最小化最差关节的
workbench-tune-subject-to = 约束条件（每个关节）：
workbench-tune-over-ranges = 搜索参数（及其范围）：
workbench-tune-robust = 在不确定对象上
workbench-tune-robust-hover = 每个点都在同一组采样对象上运行：代价是这些对象代价的一个统计量，且限制须在每个对象上成立
workbench-tune-statistic = 统计量
workbench-tune-corners = 角点
workbench-tune-corners-hover = 将均匀分布区域的角点加入对象，随参数增大的效应在那里最严重
workbench-tune-remove = 删除
workbench-tune-add-limit = 添加限制
workbench-tune-stopped = 整定意外停止
workbench-tune-over-plants = （{ $count } 个对象上的 { $statistic }）
workbench-tune-best = 最优 { $cost }{ $over } = { $best }（起点 { $start }，降低为 1/{ $ratio }）
workbench-tune-at-edge = 位于其范围边缘：{ $fields }（更宽的范围可能找到更优解）
workbench-tune-none-feasible = 尚无可行设置（起点 { $cost } = { $start }）
workbench-tune-evaluating-start = 正在评估起点
workbench-tune-apply-pin = 应用并固定
workbench-tune-apply-pin-hover = 将起始配置和整定后的配置固定为设计并加以比较，并实时运行整定后的配置
workbench-tune-applied = 已应用整定后的设置（{ $cost } 降低为 1/{ $ratio }），并与起点比较
workbench-tune-fresh-plants = { $count } 个新对象（种子 { $seed }）
workbench-tune-checking = 正在 { $plants } 上检验起点和最优点
workbench-tune-check-failed = 在 { $plants } 上的检验失败：{ $why }
workbench-tune-fresh-compared = 起点 { $start }，最优 { $best }（降低为 1/{ $ratio }）
workbench-tune-fresh-outcomes = 起点 { $start }，最优 { $best }
workbench-tune-fresh-result = 在 { $plants } 上：最差 { $cost } { $compared }，检验用时 { $seconds } s（{ $runner }）
workbench-tune-fresh-held = 所有限制在每个新对象上均成立
workbench-tune-fresh-fails = 最优点在 { $samples } 个新对象中的 { $failed } 个上不满足：{ $why }
workbench-tune-diverged = 发散（{ $reason }）
workbench-tune-not-measured = 未测量

## 鲁棒性运行

workbench-robust-no-controller = 请勾选一个当前运行中的控制器
workbench-robust-no-runs = 尚无运行
workbench-robust-fields = 对象的不确定字段，每行一个（LOW..HIGH 均匀分布，MEAN~SD 正态分布）：
workbench-robust-fields-hover = 可用字段：{ $fields }
workbench-robust-envelope-error = 关节 { $joint } 在 { $plants } 个对象上的位置误差：最小-最大与 5-95% 带，名义对象的运行为曲线
workbench-robust-envelope-torque = 关节 { $joint } 在 { $plants } 个对象上的力矩：最小-最大与 5-95% 带，名义对象的运行为曲线
workbench-robust-table-maximises = 各对象上的 { $metric }（最差关节），以及使其最大的对象：
workbench-robust-table-minimises = 各对象上的 { $metric }（最差关节），以及使其最小的对象：
workbench-robust-min = 最小
workbench-robust-max = 最大
workbench-robust-diverged = 发散数
workbench-robust-load = 载入对象 { $plant }
workbench-robust-load-hover = 实时运行此对象：载入复现它的配置
workbench-robust-loaded = 已载入 { $controller } 在 { $metric } 上的最差对象：种子 { $seed } 的对象 { $plant }

## 观测器内部

workbench-observer-none = 没有带观测器的控制律在运行：请添加 L2 + 自适应模糊或传统模糊
workbench-observer-at-snapshot = t = { $at } s，即拖动到的 { $scrubbed } s 处或之前的快照（每 { $every } s 一个）
workbench-observer-live = 实时，t = { $time } s
workbench-observer-no-state = 此时刻未保存观测器状态
workbench-observer-summary = { $when }；每关节 { $rules } 条规则，beta = { $beta }，|W| = { $norm }
workbench-observer-joint = 关节 { $joint }
workbench-observer-rule = 规则 ({ $row }, { $column })：{ $contribution } = { $weight } x { $activation }
workbench-observer-strongest = 最强的 { $strongest } 条贡献 { $shown }；其余 { $others } 条规则贡献 { $rest }
workbench-observer-beyond-span = （超出范围）
workbench-observer-weights-columns = W；列为 { $input }
workbench-observer-weights-hover = { $rules } 条规则的权值：行为第一个输入的隶属函数，列为第二个输入的；红色为正，蓝色为负，最大 |w| = { $strongest }；带框的是最活跃的规则
workbench-observer-conventional = { $count } 个权值（m^(2n)，覆盖所有关节的输入）：从 { $low } 到 { $high }
workbench-observer-energy = V(t) = 1/2 s' M s + |W|^2 / (2 beta)（取 W* = 0）；1/2 s' M s 用真实对象的 M，1/2 s' M0 s 用控制器的名义 M0
workbench-observer-scrubbed = 拖动到的时刻

## 你的控制律

workbench-law-apply = 应用（Ctrl+Enter）
workbench-law-apply-hover = 将此控制律作为“{ $script }”与其他控制律一同运行；所有运行从 t = 0 重新开始
workbench-law-apply-disabled = 控制律无法编译：请查看标出的行
workbench-law-observer = 同时运行观测器（x.dhat）
workbench-law-observer-hover = 逐关节的自适应模糊观测器与脚本一同运行，并把它的估计交给脚本；力矩完全由脚本给出
workbench-law-start-from = 从模板开始：
workbench-law-template-hover = 用模板“{ $template }”替换文本（可以恢复）
workbench-law-back = 恢复你的文本
workbench-law-back-hover = 最后一次套用模板之前的文本
workbench-law-heading = 控制律（Rhai）：fn control(x) 返回力矩
workbench-law-compiles-applied = 可以编译；这就是作为“{ $script }”运行的控制律
workbench-law-compiles-edited = 可以编译；应用之后已被编辑（点击“应用”运行此文本）
workbench-law-compiles = 可以编译；点击“应用”与其他控制律一同运行
workbench-law-help = 控制律的输入与返回值
workbench-law-help-called = fn control(x) 在每个控制周期（配置中的控制周期）被调用一次。
workbench-law-help-state = x.t, x.dt；x.q, x.dq（测量值）；x.qd, x.dqd, x.ddqd（参考轨迹）；x.e = q - qd, x.de, x.s = de + c e；
workbench-law-help-model = x.M、x.C（按行）和 x.G：在 (q, q') 处的名义模型；x.gains：滑块上的 c, kp, kd, k, boundary_layer, lambda, beta；
workbench-law-help-dhat = x.dhat：同时运行观测器时可用；x.state：上一次调用作为 state 返回的内容（t = 0 时为空）。
workbench-law-help-return = 返回 tau（一个数组，每个关节一个数），或 { $map }。
workbench-law-help-signals = 最多四个信号会画在“{ $plot }”曲线图中（曲线图菜单），并导出为 script_NAME。
workbench-law-help-helpers = 辅助函数：add(a, b), sub(a, b), scale(k, a), mul(M, v), dot(a, b), norm(a), zeros(n), transpose(M)。
workbench-law-help-limit = 每次调用最多执行 100,000 次操作：陷入死循环的控制律会停止其运行并给出原因。

## 记录的日志：真实机械臂的日志、拟合的摩擦及其给出的被控对象

workbench-window-recorded-log = 记录的日志
workbench-log-open = 打开日志…
workbench-log-open-hover = 真实机械臂记录的日志：普通 CSV（t、q1..、可选 dq1..、tau1..）、UR 的 RTDE 记录，或 sensor_msgs/JointState 的 MCAP 文件。也可拖放到窗口上
workbench-log-fit-again = 按当前配置重新拟合
workbench-log-fit-again-hover = 针对当前配置的机械臂重新计算残差、拟合和回放的观测器
workbench-log-none = 尚无日志：打开一个，或将 CSV 拖放到窗口上
workbench-log-refused = 无法读取 { $origin }：{ $error }
workbench-log-summary = { $origin }：{ $format } 日志，{ $joints } 个关节，{ $samples } 个样本，{ $rate } Hz，共 { $span } s
workbench-log-against = 对照 { $config } 的名义机械臂，关节按{ $pairing }配对
workbench-log-by-name = 名称
workbench-log-by-order = 顺序
workbench-log-table = 按日志拟合的摩擦
workbench-log-joint = 关节
workbench-log-coulomb = 库仑
workbench-log-viscous = 黏性
workbench-log-offset = 偏置
workbench-log-samples = 样本
workbench-log-rms-left = 剩余 rms
workbench-log-payload = 末端负载：{ $mass } kg
workbench-log-clamped-coulomb = { $joint } 的库仑摩擦拟合为 { $value }，在被控对象中取 0
workbench-log-clamped-viscous = { $joint } 的黏性摩擦拟合为 { $value }，在被控对象中取 0
workbench-log-clamped-payload = 负载拟合为 { $value } kg，在被控对象中取 0
workbench-log-use = 用作被控对象
workbench-log-use-hover = 被控对象改为日志所描述的：此机械臂、拟合的负载及各关节拟合的摩擦。控制器随后针对被记录的机械臂运行
workbench-log-used = 被控对象现在是 { $origin } 所描述的
workbench-log-plot-joint = 关节
workbench-log-residual = r，残差
workbench-log-dhat = { $law } 回放的 d_hat
workbench-log-friction = 拟合的摩擦
workbench-log-replay-note = d_hat：{ $law } 的观测器以日志的位置和速度对照此配置的参考输入，按仿真中的方式自适应（这是它本会给出的估计，而非机械臂控制器实际所为）
workbench-log-method = r = tau − (M0 q'' + C0 q' + G0)，基于名义模型；q' 和 q'' 取自每个样本前后 ±{ $ms } ms 内拟合的二次多项式（居中：滤波不引入延迟）。摩擦在关节单向运动快于 { $speed } rad/s 处拟合；± 一个标准误差
workbench-log-other-arm = 该拟合基于另一机械臂：用作被控对象前请按当前配置重新拟合
