"""The sensor layers of the bundled reference machines, by drive.

`imm-ident simulate --seed` records a clean run through one of these (noise, ADC
resolution and span, zero errors, sample clocks, jitter), and the bundled datasets
(datagen/bundled.py) and the zoo (datagen/) were recorded through them. The dataset
cards (datasets/*/README.md) list every setting with its reason.
"""

from __future__ import annotations

from imm_ident.sim.sensors import Sensor, SensorLayer

BAR = 1.0e5  # [Pa]
MM = 1.0e-3  # [m]
RPM = 1.0 / 60.0  # [rev/s]

# Sizes are those of usual data sheets (the dataset cards list them with their reasons):
# hydraulic pressure transducers 0-250 bar on a 4-20 mA input that reads a little below
# zero (a precision one on the cylinder, an ordinary one with a zero error on the pump
# side); a melt pressure transducer 0-2500 bar; a 1 um absolute linear encoder on the
# screw; the servo drive's own encoder for the pump speed and its current-based torque
# estimate over the fieldbus at 250 Hz; a nozzle thermocouple at 10 Hz.

SERVO_SENSORS = SensorLayer(
    sensors={
        "screw_position": Sensor(resolution=1.0e-6),
        "screw_velocity": Sensor(noise=0.2 * MM, resolution=0.01 * MM),
        # a precision transducer: sample-to-sample noise behind the 1 kHz anti-aliasing
        # filter 0.02 % FS (the dry-run friction is only 1.2-2.3 bar of it); the accuracy
        # class of such sensors (0.1-0.3 % FS) shows as a zero error, here on the pump side
        "cylinder_pressure": Sensor(noise=0.05 * BAR, span=(-5.0 * BAR, 250.0 * BAR), bits=16),
        # the one sensor with a zero error: +0.6 bar (0.24 % FS), as a drifted transducer
        "pump_pressure": Sensor(noise=0.5 * BAR, span=(-5.0 * BAR, 250.0 * BAR), bits=12, offset=0.6 * BAR),
        "melt_pressure": Sensor(noise=2.5 * BAR, span=(-50.0 * BAR, 2500.0 * BAR), bits=16),
        "pump_speed": Sensor(noise=0.3 * RPM, resolution=0.1 * RPM),
        # the controller's own set point, logged in the cycle it was computed
        "pump_speed_setpoint": Sensor(nearest=True),
        "motor_torque": Sensor(noise=0.75, resolution=0.01, rate=250.0, phase=0.3e-3),
        "melt_temperature": Sensor(noise=0.3, resolution=0.1, rate=10.0, phase=20e-3),
    },
    rate=1000.0,
    jitter=15e-6,
    drop=("servo_valve_opening",),
    tick=1e-6,
)

VALVE_SENSORS = SensorLayer(
    sensors={
        # potentiometric position transducer, 0-200 mm on a 16-bit input
        "screw_position": Sensor(noise=2.0e-6, span=(0.0, 0.2), bits=16),
        "screw_velocity": Sensor(noise=0.3 * MM, resolution=0.01 * MM),
        # 0-3000 psi (207 bar) transducers, 0.15 % FS noise, 14-bit DAQ
        "line_pressure": Sensor(noise=0.3 * BAR, span=(-3.0 * BAR, 207.0 * BAR), bits=14),
        "cylinder_pressure": Sensor(noise=0.3 * BAR, span=(-3.0 * BAR, 207.0 * BAR), bits=14),
        # the computer's commands, logged as sent
        "flow_valve_voltage": Sensor(hold=True),
        "relief_valve_voltage": Sensor(hold=True),
    },
    rate=1000.0,
    jitter=20e-6,
    tick=1e-6,
)
