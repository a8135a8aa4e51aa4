format: grasp-trial/1
subject: S2
condition: {vision: false}
