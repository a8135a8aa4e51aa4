format: grasp-trial/1
subject: S1
