format: grasp-trial/1
subject: S2
condition: {speed: slow, mass_g: 30, vision: false}
files: {forces: log 2.csv}
