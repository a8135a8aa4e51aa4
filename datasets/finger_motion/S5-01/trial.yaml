format: grasp-trial/1
subject: S5
condition: {vision: false}
