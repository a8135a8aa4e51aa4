format: grasp-trial/0
