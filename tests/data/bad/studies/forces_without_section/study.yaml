format: grasp-study/1
experiment: contact_force
