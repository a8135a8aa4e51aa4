format: grasp-trial/1
subject: S3
condition: {designated: thumb}
