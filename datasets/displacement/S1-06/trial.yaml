format: grasp-trial/1
subject: S1
condition: {speed: slow, mass_g: 120}
