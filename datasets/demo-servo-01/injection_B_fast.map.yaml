# Channel map of the trace export injection_B_fast.csv: vendor column names, units,
# and the controller's signs (pump speed and torque negative when delivering,
# velocity positive while injecting).
time: {source: Time, unit: ms}
channels:
  screw_position: {source: "Injection1.sv_rScrewPosition", unit: mm}
  screw_velocity: {source: "Injection1.sv_rScrewVelocity", unit: mm/s, scale: -1}
  cylinder_pressure: {source: "Injection1.sv_rActPressure", unit: bar}
  pump_pressure: {source: "Pump1.sv_rSystemPressure", unit: bar}
  melt_pressure: {source: "Injection1.sv_rMeltPressure", unit: bar}
  pump_speed: {source: "Pump1.sv_rCanRpm", unit: rpm, scale: -1}
  pump_speed_setpoint: {source: "Pump1.sv_rSetRpm", unit: rpm, scale: -1}
  motor_torque: {source: "Pump1.sv_rMotorTorque", unit: N m, scale: -1}
  melt_temperature: {source: "Nozzle1.sv_rActTemp", unit: degC}
metadata:
  experiment: injection
  machine: demo-servo-01
  mold: B
  polymer: PP
