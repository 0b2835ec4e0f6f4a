robot: ../../../config/robots/aros.yaml
end_effector: hand
