# common: zh-CN
# 全应用共用的词语：控制器名称与可调字段名称（核心表：`fuzzyarm parameters`）。数学符号保持原样。

## 控制器（图例、表格、复选框）
controller-pd = PD + 重力补偿
controller-smc = 滑模
controller-l2 = L2 鲁棒，无观测器
controller-proposed = L2 + 自适应模糊（逐关节）
controller-conventional = L2 + 传统模糊
controller-script = 你的脚本

## 可调字段：滑块的名称及其悬停提示

field-control-c-name = c（滑模面斜率）
field-control-c-help = s = e' + c e（公式 6；论文印刷的公式 6 写作 c e'，属印刷错误：若为 c e'，滑模变量将不含位置误差）。SMC 和 L2 控制律使用此参数。
field-control-observer-beta-name = beta（自适应增益）
field-control-observer-beta-help = 公式 13：w' = -beta s phi（符号与论文印刷一致；它抵消 V 的交叉项）
field-control-l2-lambda-name = lambda（L2 衰减水平）
field-control-l2-lambda-help = 公式 12：s 上的增益为 1/(2 lambda^2) + 1/2。论文印刷的公式 15-16 在应由 lambda^2 配方之处写成了 beta 的平方；指标下方显示的界使用 lambda^2。
field-control-smc-k-name = K（SMC）
field-control-smc-k-help = 论文未给出 SMC 增益；50 N m 为本程序所取
field-control-smc-boundary-layer-name = SMC 边界层
field-control-smc-boundary-layer-help = 0 = 精确的 sgn(s)；否则为 sat(s / 宽度)
field-control-pd-kp-name = Kp（PD）
field-control-pd-kp-help = PD 的刚度，逐关节；论文未给出 PD 增益：100 N m/rad 为本程序所取
field-control-pd-kd-name = Kd（PD）
field-control-pd-kd-help = PD 的阻尼，逐关节；论文未给出 PD 增益：20 N m s/rad 为本程序所取
field-control-observer-memberships-name = 每个输入的隶属函数数
field-control-observer-memberships-help = 模糊观测器每个输入的隶属函数个数：所提观测器每个关节 m^2 条规则，传统观测器 m^(2n) 条；修改后从 t = 0 重新开始
field-control-observer-width-factor-name = 隶属函数宽度
field-control-observer-width-factor-help = 每个高斯隶属函数的宽度，以中心间距的倍数表示（1：宽度 = 间距）
field-plant-friction-coulomb-name = 库仑摩擦
field-plant-friction-coulomb-help = d = F sgn(q')，逐关节（论文第 4.2 节：30 N m）；实时生效
field-plant-mass-scale-name = 质量与惯量比例
field-plant-mass-scale-help = 连杆真实质量与惯量相对于控制器模型的比例；修改后重新开始
field-simulation-dt-name = dt
field-simulation-dt-help = 固定的 RK4 步长；控制周期为其整数倍；修改后重新开始
field-simulation-control-period-name = 控制周期
field-simulation-control-period-help = 采样控制器的运行间隔，为 dt 的整数倍（其间零阶保持）；修改后重新开始
field-simulation-horizon-name = 指标时域
field-simulation-horizon-help = 一次运行及指标窗口的时长；修改后重新开始

## 曲线图（核心表）：菜单中的简称，以及它显示的内容

plot-error-label = 位置误差 e
plot-error-title = 位置误差 e
plot-velocity-label = 速度误差 e'
plot-velocity-title = 速度误差 e'
plot-torque-label = 力矩 tau
plot-torque-title = 力矩 tau
plot-disturbance-label = 扰动
plot-disturbance-title = 扰动：估计值 d_hat 与真实值 d 对比
plot-bound-label = L2 界
plot-bound-title = 公式 12 的 L2 界：J_s(t) = int |s|^2 dt（实线）<= B(t) = lambda^2 int |d|^2 dt + s(0)'M0 s(0)（虚线）；对数坐标
plot-sliding-label = 滑模变量 s
plot-sliding-title = 滑模变量 s = e' + c e
plot-script-label = 脚本信号
plot-script-title = 脚本控制律的信号（fn control 返回值中的 signals）

## 指标（核心表）：行标签、窄列标题、所度量的内容

metric-max-abs-e-label = max |e|
metric-max-abs-e-column = max |e|
metric-max-abs-e-about = 在 [0, 时域] 内的最大位置误差
metric-max-abs-de-after-settle-label = 稳定后 max |e'|
metric-max-abs-de-after-settle-column = 稳定后 max |e'|
metric-max-abs-de-after-settle-about = 调节时间之后的最大速度误差
metric-rms-e-label = RMS e
metric-rms-e-column = RMS e
metric-rms-e-about = 在 [0, 时域] 内位置误差的均方根
metric-max-abs-e-after-2s-label = 2 s 后 max |e|
metric-max-abs-e-after-2s-column = max |e| > 2 s
metric-max-abs-e-after-2s-about = 稳态精度：2 s 之后的最大位置误差
metric-peak-abs-tau-label = 峰值 |tau|
metric-peak-abs-tau-column = 峰值 |tau|
metric-peak-abs-tau-about = 在 [0, 时域] 内施加的最大力矩
metric-tau-pp-after-2s-label = 2 s 后 tau 峰峰值
metric-tau-pp-after-2s-column = tau 峰峰值 > 2 s
metric-tau-pp-after-2s-about = 2 s 之后力矩的峰峰值范围
metric-chattering-index-label = 抖振
metric-chattering-index-column = 抖振
metric-chattering-index-about = 每秒仿真时间内力矩的总变差
metric-max-abs-tau-rate-label = max |tau'|
metric-max-abs-tau-rate-column = max |tau'|
metric-max-abs-tau-rate-about = 力矩在相邻两个积分步之间的最大变化，按每秒计
metric-rms-dhat-error-after-1s-label = 1 s 后 RMS d_hat - d
metric-rms-dhat-error-after-1s-column = RMS d_hat - d
metric-rms-dhat-error-after-1s-about = 观测器估计值与真实扰动的偏差，1 s 之后的均方根（RMS）
metric-l2-margin-label = L2 裕度 B / J_s
metric-l2-margin-column = L2 界 J_s <= B
metric-l2-margin-about = 公式 12 的 L2 控制律保证 J_s(t) = int_0^t |s|^2 dt <= B(t) = lambda^2 int_0^t |eps|^2 dt + 2 V(0)，其中 V = 1/2 s'M0 s + |W - W*|^2 / (2 beta)。理想权值 W* 未知：W* = 0 总是容许的，因此 eps = d（相对名义模型的真实总扰动），且在 W(0) = 0 时 2 V(0) = s(0)' M0(q(0)) s(0)。B/J_s 表示该界的保守程度。证明针对连续时间控制律；控制周期较大时采样控制可能破坏它，此时这里显示“不成立”。（论文印刷的公式 15-16 把补全平方所用的 lambda^2 写成了 beta^2。）

## Tunable fields: a picker's or an axis's short label, with the unit

field-control-c-label = c, 1/s
field-control-observer-beta-label = beta
field-control-l2-lambda-label = lambda
field-control-smc-k-label = K (SMC), N m
field-control-smc-boundary-layer-label = 边界层，rad/s
field-control-pd-kp-label = Kp, N m/rad
field-control-pd-kd-label = Kd, N m s/rad
field-control-observer-memberships-label = 隶属函数数 m
field-control-observer-width-factor-label = 隶属函数宽度
field-plant-friction-coulomb-label = 库仑摩擦，N m
field-plant-mass-scale-label = 质量失配（比例）
field-simulation-dt-label = dt, s
field-simulation-control-period-label = 控制周期，s
field-simulation-horizon-label = 指标时域，s

## The law editor's templates

template-pd-label = PD + 重力补偿
template-computed-torque-label = 带 PID 的计算力矩法
template-sliding-mode-label = 滑模
template-l2-label = 论文的 L2 控制律

## The views a lesson points at (a plot is named by its label)

view-arm = 机械臂视图
view-metrics = 指标表
view-observer = 观测器内部
view-lesson = 课程面板

## 内置预设的说明（当前配置与该预设一致时显示在预设下方）

preset-panda-description = Franka Emika Panda（example-robot-data 的 URDF），手指锁定：机械臂的七个关节在就绪位姿（ready）附近按余弦运动，大关节上的库仑摩擦为 4.35 N m，腕部为 0.6 N m，控制频率 1 kHz。增益依据该机械臂推导（README，“Your own robot”）；传统观测器的 5^14 条规则超出了上限。
preset-paper-friction-description = 论文第 4.2 节：与 paper-nominal 相同，并在两个关节上加入库仑摩擦 d = 30 sgn(q')。
preset-paper-mismatch-description = 第 4.2 节的摩擦，外加比控制器名义模型重 20% 的被控对象（所有连杆的质量和惯量 x 1.2）。论文未给出这种情形的数据。
preset-paper-nominal-description = 论文第 4.1 节：二连杆机械臂（两根均匀杆，|g| = 1），q1d = q2d = sin t，从静止开始，无扰动，采用论文的增益 c = 20, beta = 800, lambda = 0.03。
preset-three-link-description = 三根均匀杆（2, 1.5, 1 kg; 1, 0.8, 0.6 m），处于完整重力 9.81 m/s^2 下，参考轨迹为相位错开的正弦，库仑摩擦 10 N m。并非出自论文：展示该方法在两个以上连杆时的表现。
preset-ur5-circle-description = Universal Robots UR5：tool0 的原点沿半径 0.1 m 的圆运动，4 s 转一圈；圆位于机器人前方 x = 0.5 m 的竖直平面内，圆心在 (0.5, 0.11, 0.43) m，从圆的最高点出发，按右手定则绕 +x 旋转；工具的姿态保持与就绪位姿（ready）时相同。关节的参考轨迹由阻尼最小二乘逆运动学求得；被控对象与增益同 ur5 预设。
preset-ur5-description = Universal Robots UR5（example-robot-data 的 URDF）：每个关节在肘部朝上的就绪位姿（ready）附近按幅值 0.5 rad 的余弦运动，大关节上的库仑摩擦为 7.5 N m，腕部为 1.4 N m，控制频率 1 kHz。增益依据该机械臂推导（README，“Your own robot”）；传统观测器的 5^12 条规则超出了上限。
