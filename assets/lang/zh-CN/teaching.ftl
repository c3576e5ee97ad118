# teaching: zh-CN

## The lesson panel
teaching-no-lesson = 未打开课程：请从“课程”菜单中选择一门，或在链接中添加 &lesson=NAME（{ $names }）。
teaching-step-of = 第 { $step } 步，共 { $count } 步：{ $title }
teaching-previous = 上一步
teaching-next = 下一步
teaching-reset-step = 重置步骤
teaching-reset-step-hover = 恢复该步骤自身的设置，从 t = 0 开始
teaching-close = 关闭
teaching-rejected-fix = 请修改文件（fuzzyarm lesson check FILE 会列出相同的问题），然后重新打开。
teaching-dismiss = 关闭提示
teaching-look-at = 请观察：{ $views }
teaching-open-observer = 打开“观测器内部”

## A step's goal
teaching-goal = 目标
teaching-condition-holds = 满足
teaching-condition-fails = 不满足
teaching-condition-waits = 等待中
teaching-run-to-end = 运行到结束
teaching-run-to-end-hover = 以机器所能达到的最快速度仿真到时域终点
teaching-show-me = 演示给我看
teaching-show-me-hover = 以满足目标的修改重新开始该步骤
teaching-goal-met = 目标已达成
teaching-goal-not-met = 未达成（在 t = { $at } s 时判定）
teaching-goal-waiting = 将在 t = { $at } s 时判定（当前 { $now } s）；目前的数值：

## A step's prediction
teaching-predict = 预测
teaching-predict-waiting = 各运行停在 t = 0，等待你的回答。
teaching-predicted = 你的预测：{ $choice }。
teaching-predict-measured-at = 将在 t = { $at } s 时测量（当前 { $now } s）。
teaching-run-to-answer = 运行到揭晓答案
teaching-predict-not-measured = 未能测量：{ $problem }
teaching-predict-right = 正确。
teaching-predict-measured = 测量结果：{ $answer }。
teaching-predict-commit = 提交预测
teaching-direction-larger = 更大
teaching-direction-smaller = 更小
teaching-direction-same = 大致相同

## The Lessons menu
teaching-menu-loading = 正在从网站获取
teaching-menu-broken = 该课程未通过检查：打开它查看原因

## Recording a lesson
teaching-record-intro = 先把应用设置成课程开始时的状态，然后开始录制。每个步骤会保存自上一步以来更改的设置、显示的视图、一段文字，以及可选的目标。
teaching-record-start = 从这里开始录制
teaching-record-lesson-title = 课程标题
teaching-record-summary = 简介
teaching-record-steps = 已录制 { $count } 个步骤
teaching-record-remove-last = 删除最后一步
teaching-record-solution-intro = 现在修改设置，直到满足目标，然后录制：这就是“演示给我看”所应用的设置。
teaching-record-solution = 录制解答
teaching-record-solution-done = 解答已录制
teaching-record-step-done = 步骤已录制
teaching-record-export = 导出课程（JSON）
teaching-record-discard = 丢弃
teaching-record-step-heading = 第 { $step } 步
teaching-record-title = 标题
teaching-record-text-hint = 该步骤要求全班观察或完成的内容
teaching-record-no-changes = 自上一步以来没有更改任何设置
teaching-record-keeps = 保存：{ $changes }
teaching-record-highlight = 突出显示：
teaching-record-goal = 基于实时指标的目标
teaching-record-threshold-hover = 阈值；请直接输入
teaching-record-goal-text-label = 目标文字
teaching-record-goal-text = 使 { $controller } 的 { $metric } { $comparison } { $threshold }。
teaching-record-solution-first = 请先录制上一步的解答
teaching-record-needs-text = 该步骤需要标题和文字
teaching-record-no-step = 尚未录制任何步骤
teaching-record-solution-empty = 请修改设置使其满足目标，然后再录制
teaching-record-no-goal = 最后一步没有目标

## The course page (#lms-origin=)
teaching-course-bad-origin = #lms-origin={ $origin }：不是有效的源（http:// 或 https://，一个主机，至多一个端口）；页面不会向任何课程页面报告
teaching-course-unread-origin = #lms-origin={ $origin }：浏览器无法读取该源
teaching-course-no-window = 没有窗口
teaching-course-no-parent = 没有父窗口
teaching-course-no-frame = #lms-origin={ $origin }：页面不在框架中，因此没有课程页面能收到它的消息
teaching-course-unheard = 无法接收课程页面的消息：{ $error }
