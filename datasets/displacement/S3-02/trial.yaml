format: grasp-trial/1
subject: S3
condition: {speed: fast, mass_g: 120}
