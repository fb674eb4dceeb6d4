#--set task.trajectory={type: sine, duration_s: 10}
#--set controller.manipulability.mode=objective
#--set robot.arm=[0, -2.3, -1.5, -2.3, -1.5, 1.5]
#--set controller.bounds.base=[0.4, 0.4, 0.2]
task:
  mode: position
