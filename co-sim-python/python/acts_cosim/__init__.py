"""acts_cosim: the acts-cosim FMI 2.0 co-simulation master (the `cosim` CLI's engine) for Python.

Both functions follow fmpy's conventions and return a numpy structured array: field 'time' first
(s), then one field per recorded variable; Reals float64, Integers and Enumerations int32, Booleans
bool. The results are the numbers `cosim` writes to its CSV for the same run, bit for bit.

    simulate_system(ssd, *, start_time=None, stop_time=None, step_size=None, algorithm='jacobi',
                    output_interval=None, start_values=None, input=None, output=None,
                    max_retries=0, parallel=False, progress=None, progress_every=100)
    simulate_fmu(fmu, *, start_time=None, stop_time=None, step_size=None, output_interval=None,
                 start_values=None, input=None, output=None, max_retries=0,
                 progress=None, progress_every=100)

- ssd / fmu: path of an SSP system (.ssd or zipped .ssp) or of one FMI 2.0 Co-Simulation FMU.
- start_time, stop_time, step_size (s): default as fmpy picks them (DefaultExperiment, else 0, 1 and
  a step from the span); step_size is the base communication step h.
- algorithm: 'jacobi' or 'gauss-seidel' (simulate_fmu has one FMU: no choice to make).
- output_interval (s): a row every round(output_interval / h) steps (default: every step).
- start_values: {name: bool | int | float | str}; 'element.variable' or a root connector's name for a
  system, the bare variable name for an FMU (as `cosim --set`).
- input: a structured array, field 'time' first, one field per input ('element.variable' for a
  system); Reals interpolated linearly, Integers and Booleans held (fmpy's and `cosim --input`'s rule).
- output: the variables to record, in this order (default: every output, Reals, Integers, Booleans).
- max_retries: step halvings after fmi2Discard (needs FMU-state support; 0: stop there).
- parallel: step independent FMUs on two threads (Jacobi only).
- progress: called as progress(time) every `progress_every` recorded rows, the GIL held for the call
  only (the FMUs step with the GIL released); an exception it raises stops the run (the FMUs are
  terminated) and propagates out of simulate_*. Ctrl-C (KeyboardInterrupt) stops a run the same
  way, checked every `progress_every` rows with or without a callback.

Errors raise CosimError(message) with `exit_code` (what `cosim` exits with: 1 I/O, 2 usage,
3 FMU refused, 4 system refused, 5 fmi2Discard, 6 an FMU's fmi2Error/fmi2Fatal), `kind` (the class
as a word) and `result` (the rows recorded before the failure, or None).
"""

from ._acts_cosim import CosimError, simulate

__all__ = ["CosimError", "simulate_fmu", "simulate_system"]


def simulate_system(ssd, **options):
    """Runs the SSP system `ssd` (.ssd or zipped .ssp); the options are the module's (see above)."""
    return simulate(ssd, True, **options)


def simulate_fmu(fmu, **options):
    """Runs one FMI 2.0 Co-Simulation FMU; the options are the module's (see above)."""
    return simulate(fmu, False, **options)
