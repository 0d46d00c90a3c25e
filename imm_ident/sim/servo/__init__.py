"""Simulator of the servo-pump injection unit (see .machine); split into modules next."""

from imm_ident.sim.servo.machine import *  # noqa: F401,F403
