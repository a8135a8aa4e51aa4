format: grasp-trial/1
subject: S1
condition: {speed: {a: 1}}
