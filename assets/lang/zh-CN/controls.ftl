# controls: zh-CN
controls-language = 语言
controls-language-hover = 应用界面文字的语言；带 #lang=en、#lang=es 或 #lang=zh-CN 的链接会以该语言打开

## 左侧面板的各节

controls-section-controllers = 控制器
controls-section-gains = 增益
controls-section-observer = 观测器
controls-section-plant = 被控对象
controls-section-simulation = 仿真
controls-section-designs = 设计（固定与比较）
controls-section-configuration = 配置（JSON、CSV）
controls-section-display = 显示
controls-section-faithfulness = 与论文印刷版本的差异

## 显示

controls-ui-scale = 界面缩放
controls-ui-scale-hover = 所有绘制内容的大小（原生应用中也可用 Ctrl + 和 Ctrl -）
controls-high-contrast = 高对比度
controls-high-contrast-hover = 黑底白字，每个控件带边框，获得焦点的控件显示为黄色
controls-sound = 收听跟踪误差
controls-sound-hover = 一个音高随某次运行的最大关节误差变化的音符：误差 { $low_error } rad 及以下时为 { $low_pitch } Hz，{ $high_error } rad 及以上时为 { $high_pitch } Hz，按对数刻度变化
controls-sound-refused = 没有声音：{ $reason }
controls-heard-run = 收听的运行
controls-heard-none = 无
controls-volume = 音量

## 可调字段表的滑块

controls-no-row = { $path }：表中没有这一行
controls-joints-differ = { $name }，关节 1（各关节不同；按比例缩放全部）

## 仿真器与论文印刷版本的不同之处

controls-faithfulness-sliding = 论文印刷的公式 6 为 s = e' + c e'。这样 s 将不含位置误差；控制律是建立在 s = e' + c e 之上的，本仿真器也是如此。
controls-faithfulness-square = 公式 15-16 在应由 lambda^2 完成配方之处写成了 beta^2：s 上的增益为 1/(2 lambda^2) + 1/2，指标下方的 L2 界使用 lambda^2。
controls-faithfulness-inertia = 论文印刷的名义惯性矩阵 M0 不是正定的（在 q2 = pi 处其行列式为负），因此不存在具有该矩阵的机械臂。本程序的机械臂是与印刷常数相一致的模型：两根均匀杆，质量分别为 2/3 kg 和 4/3 kg，长 1.5 m，重力缩放为 1。
controls-faithfulness-coriolis = 论文印刷的科氏力矩阵与印刷的 M 不对应。此处 C 由 M 的 Christoffel 符号求得，因此 M' - 2C 为斜对称矩阵，这正是稳定性证明所需要的。
controls-faithfulness-gains = 论文未给出 PD 与滑模控制的增益：Kp = 100、Kd = 20 和 K = 50 N m 为本程序所取，凡与它们进行的比较都会注明。
controls-faithfulness-urdf = 对于来自 URDF 的机器人（ur5、panda），腕部比肩部轻约一百倍，论文的 -k s 会因此受到牵制。此时 s 项按惯量加权，即 -k M0 s / lambda_min(M0)：每个关节都以最轻关节的速度收敛，且 L2 界在相同的 lambda 下仍然成立（只要机械臂不比在其构型网格上求得的 lambda_min(M0) 更轻）。论文的预设仍保留 -k s。

## 预设与控制器

controls-preset = 预设
controls-preset-custom = （自定义）
controls-controllers-restart = （更改所选控制器将从 t = 0 重新开始）

## 增益

controls-sliding-gain = s 上的增益：{ $gain }
controls-inertia-weighting = 按惯量加权 s 项
controls-inertia-weighting-hover = 以 -k M0(q) s / lambda_min(M0) 代替论文的 -k s：每个关节以最轻关节的速率收敛，且只要机械臂不比在网格上求得的 lambda_min(M0) 更轻，L2 界在相同的 lambda 下仍然成立。适用于各关节惯量相差上百倍的机械臂（URDF 预设使用此项）。

## 观测器

controls-rules = 规则数：每个关节 { $proposed }（所提方法），{ $conventional }（传统方法，m^{ $exponent }）
controls-rules-too-many = 过多
controls-rules-over = 超过上限 { $limit }：传统控制器无法运行
controls-observer-inputs = 输入
controls-observer-inputs-paper = (e, s) 论文
controls-modification = 鲁棒修正
controls-modification-hover = 超出论文范围：限制观测器的权值，而公式 13 会任其漂移（Ioannou 与 Sun）
controls-modification-none = 无（论文原式）
controls-modification-sigma = sigma 修正
controls-modification-e = e 修正
controls-modification-projection = 投影
controls-modification-dead-zone = 死区
controls-modification-radius = 每个关节权值的半径
controls-modification-width = 停止自适应的条件：|s| <=

## 仿真

controls-control-steps = = { $steps } 个 dt 步长
controls-evaluation = 控制器求值方式
controls-evaluation-sampled = 采样（ZOH）
controls-evaluation-continuous = RK4 的每一级
controls-simulation-restart = （修改这些参数将从 t = 0 重新开始）

## 设计（固定与比较）

controls-pin = 固定
controls-pin-hover = 将当前配置保存为一个设计：其运行与实时运行并行仿真并以虚影绘制，指标将与之比较
controls-no-design = 尚未固定任何设计
controls-copy-link = 复制含设计的链接
controls-copy-link-hover = 指向本页的链接，包含配置和所有已固定的设计（地址栏只保留配置）
controls-design-show = 显示
controls-design-show-hover = 以虚影绘制其曲线和机械臂
controls-design-name-hover = 设计的名称，显示在图例和指标中
controls-design-compare = 比较
controls-design-compare-hover = 指标表将此设计与实时运行并列显示
controls-design-export-hover = 导出其配置
controls-design-remove = 移除
controls-design-name = 设计 { $number }
controls-design-unnamed = （未命名）
controls-designs-left-out = 部分已固定的设计被略去，其配置已不再有效：{ $designs }

## 配置的导入与导出（JSON、CSV）

controls-export-json = 导出 JSON
controls-export-json-hover = 当前配置，符合 assets/config.schema.json 的模式
controls-import = 导入 JSON 或 URDF…
controls-import-hover = 配置（.json）或机器人（.urdf）：为该机械臂生成新配置，默认值由其推导。也可将任一文件拖放到窗口上
controls-export-csv = 导出 CSV
controls-export-csv-hover = 每次运行记录的信号
controls-copy-json = 复制 JSON
controls-show-current = 显示当前配置
controls-apply-text = 应用文本
controls-apply-text-hover = 导入下方文本框中的 JSON
controls-paste-hint = 在此粘贴配置，然后点击“应用文本”
controls-rejected = { $origin } 被拒绝；未做任何更改：
controls-own-friction = 另加各关节自身的摩擦（按日志拟合）：库仑 { $coulomb } N m；负载 { $payload } kg
