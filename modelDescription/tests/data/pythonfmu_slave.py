# Source of pythonfmu_slave.xml: `pythonfmu build -f pythonfmu_slave.py` (pythonfmu 0.7.0), then
# `unzip -p PythonSlave.fmu modelDescription.xml`. Third-party generated test data for the reader.
from pythonfmu import Fmi2Causality, Fmi2Variability, Fmi2Slave, Real, Integer, Boolean, String


class PythonSlave(Fmi2Slave):
    author = "ACTS test"
    description = "Fixture with Real, Integer, Boolean and String variables & entities <x>"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.gain = 2.5
        self.u = 0.0
        self.y = 0.0
        self.count = 3
        self.enabled = True
        self.label = "hello"
        self.register_variable(Real("gain", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable, description="gain k"))
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("y", causality=Fmi2Causality.output))
        self.register_variable(Integer("count", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed))
        self.register_variable(Boolean("enabled", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        self.register_variable(String("label", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed))

    def do_step(self, current_time, step_size):
        if self.enabled:
            self.y = self.gain * self.u
        return True
