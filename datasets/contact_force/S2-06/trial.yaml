format: grasp-trial/1
subject: S2
condition: {designated: index}
