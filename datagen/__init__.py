"""Dataset tooling outside the installed package: the zoo of reference machines.

    python -m datagen.zoo --seed 1 --count 50 --out zoo/     # 50 random machines
    python -m datagen.zoo --machine issue19-servo --out zoo/ # one named member

`datagen.ranges` holds the ranges a machine is drawn from (with their sources, from
shared/spec/machine-ranges.md), `datagen.machines` draws servo-pump and valve machines
by the consistency rules, `datagen.experiments` the experiments each one runs and the
sensors that record them, `datagen.zoo` puts a machine's folder together (truth,
starting profile, logs, recipe). The bundled datasets' machinery (`datagen.bundled`:
programs, packing programs, `record_log`) does the simulating and recording, through
the sensor layers of `imm_ident.sim.presets`.
"""
