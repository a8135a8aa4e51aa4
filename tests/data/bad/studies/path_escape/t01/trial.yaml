format: grasp-trial/1
subject: S1
files: {forces: ../../../secret.csv}
