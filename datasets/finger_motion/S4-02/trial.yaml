format: grasp-trial/1
subject: S4
condition: {vision: true}
