format: grasp-trial/1
subject: S3
condition: {speed: slow, mass_g: 120}
