"""What several test modules share and is not a fixture: generators of synthetic logs
(`injection`, `valve_logs`), the reference machines of issue 19 (`reference_machines`),
and comparisons (`profiles`). Imported as `tests.helpers.NAME`; no test module imports
another test module."""
