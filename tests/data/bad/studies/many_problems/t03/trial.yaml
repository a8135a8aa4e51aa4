format: grasp-trial/1
subject: [a, b]
