format: grasp-trial/1
subject: S2
condition: {speed: fast, mass_g: 120}
