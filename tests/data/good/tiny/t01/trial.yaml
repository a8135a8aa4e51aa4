format: grasp-trial/1
subject: S1
condition: {speed: fast, mass_g: 30, vision: true}
