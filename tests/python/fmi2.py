"""A thin ctypes binding of the FMI 2.0 Co-Simulation C API, for driving an FMU's shared library directly.

Every call returns the raw fmi2Status (or pointer) so that tests can check each one; the logger callback
records every message the FMU sends, so that tests can check those too.
"""

import ctypes
from ctypes import (CFUNCTYPE, POINTER, Structure, byref, c_char, c_char_p, c_double, c_int, c_size_t,
                    c_uint, c_void_p)

OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
MODEL_EXCHANGE, CO_SIMULATION = 0, 1
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)

# The logger is variadic in C; the FMUs call it as logger(env, name, status, category, "%s", message),
# so on x86_64 a callback with six fixed arguments reads the message as its sixth.
Logger = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_char_p)
Allocate = CFUNCTYPE(c_void_p, c_size_t, c_size_t)
Free = CFUNCTYPE(None, c_void_p)
StepFinished = CFUNCTYPE(None, c_void_p, c_int)


class CallbackFunctions(Structure):
    _fields_ = [("logger", Logger), ("allocateMemory", Allocate), ("freeMemory", Free),
                ("stepFinished", StepFinished), ("componentEnvironment", c_void_p)]


_libc = ctypes.CDLL(None)
_libc.calloc.restype = c_void_p
_libc.calloc.argtypes = [c_size_t, c_size_t]
_libc.free.argtypes = [c_void_p]


class Log:
    """The messages one set of callbacks received: (instance name, status, category, message)."""

    def __init__(self):
        self.messages = []
        # Keep the ctypes callbacks alive as long as the FMU may call them.
        self._logger = Logger(self._record)
        self._allocate = Allocate(lambda n, size: _libc.calloc(n, size))
        self._free = Free(lambda p: _libc.free(p))
        self.callbacks = CallbackFunctions(self._logger, self._allocate, self._free,
                                           StepFinished(0), None)

    def _record(self, _env, name, status, category, _fmt, message):
        decode = lambda b: b.decode("utf-8", "replace") if b is not None else None
        self.messages.append((decode(name), status, decode(category), decode(message)))

    def errors(self):
        return [m for m in self.messages if m[1] in (ERROR, FATAL)]

    def clear(self):
        self.messages.clear()


def _array(ctype, values):
    return (ctype * len(values))(*values)


class Library:
    """The FMI 2.0 functions of one shared library, with their C prototypes."""

    PROTOTYPES = {
        "fmi2GetTypesPlatform": (c_char_p, []),
        "fmi2GetVersion": (c_char_p, []),
        "fmi2SetDebugLogging": (c_int, [c_void_p, c_int, c_size_t, POINTER(c_char_p)]),
        "fmi2Instantiate": (c_void_p, [c_char_p, c_int, c_char_p, c_char_p, POINTER(CallbackFunctions),
                                       c_int, c_int]),
        "fmi2FreeInstance": (None, [c_void_p]),
        "fmi2SetupExperiment": (c_int, [c_void_p, c_int, c_double, c_double, c_int, c_double]),
        "fmi2EnterInitializationMode": (c_int, [c_void_p]),
        "fmi2ExitInitializationMode": (c_int, [c_void_p]),
        "fmi2Terminate": (c_int, [c_void_p]),
        "fmi2Reset": (c_int, [c_void_p]),
        "fmi2GetReal": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)]),
        "fmi2GetInteger": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)]),
        "fmi2GetBoolean": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)]),
        "fmi2GetString": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_char_p)]),
        "fmi2SetReal": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)]),
        "fmi2SetInteger": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)]),
        "fmi2SetBoolean": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int)]),
        "fmi2SetString": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_char_p)]),
        "fmi2GetFMUstate": (c_int, [c_void_p, POINTER(c_void_p)]),
        "fmi2SetFMUstate": (c_int, [c_void_p, c_void_p]),
        "fmi2FreeFMUstate": (c_int, [c_void_p, POINTER(c_void_p)]),
        "fmi2SerializedFMUstateSize": (c_int, [c_void_p, c_void_p, POINTER(c_size_t)]),
        "fmi2SerializeFMUstate": (c_int, [c_void_p, c_void_p, POINTER(c_char), c_size_t]),
        "fmi2DeSerializeFMUstate": (c_int, [c_void_p, POINTER(c_char), c_size_t, POINTER(c_void_p)]),
        "fmi2GetDirectionalDerivative": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_uint),
                                                 c_size_t, POINTER(c_double), POINTER(c_double)]),
        "fmi2SetRealInputDerivatives": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int),
                                                POINTER(c_double)]),
        "fmi2GetRealOutputDerivatives": (c_int, [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_int),
                                                 POINTER(c_double)]),
        "fmi2DoStep": (c_int, [c_void_p, c_double, c_double, c_int]),
        "fmi2CancelStep": (c_int, [c_void_p]),
        "fmi2GetStatus": (c_int, [c_void_p, c_int, POINTER(c_int)]),
        "fmi2GetRealStatus": (c_int, [c_void_p, c_int, POINTER(c_double)]),
        "fmi2GetIntegerStatus": (c_int, [c_void_p, c_int, POINTER(c_int)]),
        "fmi2GetBooleanStatus": (c_int, [c_void_p, c_int, POINTER(c_int)]),
        "fmi2GetStringStatus": (c_int, [c_void_p, c_int, POINTER(c_char_p)]),
    }

    def __init__(self, path):
        self.dll = ctypes.CDLL(str(path))
        for name, (restype, argtypes) in self.PROTOTYPES.items():
            f = getattr(self.dll, name)
            f.restype = restype
            f.argtypes = argtypes

    def __getattr__(self, name):
        return getattr(self.dll, name)


class Instance:
    """One fmi2Component of a Library, with its own callbacks and log."""

    def __init__(self, lib, name, guid, resource_uri, fmu_type=CO_SIMULATION, logging_on=False):
        self.lib = lib
        self.log = Log()
        encode = lambda s: s.encode() if isinstance(s, str) else s
        self.c = lib.fmi2Instantiate(encode(name), fmu_type, encode(guid), encode(resource_uri),
                                     byref(self.log.callbacks), 0, int(logging_on))

    def __bool__(self):
        return bool(self.c)

    def free(self):
        if self.c:
            self.lib.fmi2FreeInstance(self.c)
            self.c = None

    # Life cycle
    def setup(self, start=0.0, stop=None):
        return self.lib.fmi2SetupExperiment(self.c, 0, 0.0, start, int(stop is not None), stop or 0.0)

    def enter_init(self):
        return self.lib.fmi2EnterInitializationMode(self.c)

    def exit_init(self):
        return self.lib.fmi2ExitInitializationMode(self.c)

    def do_step(self, t, h):
        return self.lib.fmi2DoStep(self.c, t, h, 1)

    def terminate(self):
        return self.lib.fmi2Terminate(self.c)

    def reset(self):
        return self.lib.fmi2Reset(self.c)

    # Values: each getter returns (status, values)
    def get_real(self, vrs):
        out = (c_double * len(vrs))()
        return self.lib.fmi2GetReal(self.c, _array(c_uint, vrs), len(vrs), out), list(out)

    def get_integer(self, vrs):
        out = (c_int * len(vrs))()
        return self.lib.fmi2GetInteger(self.c, _array(c_uint, vrs), len(vrs), out), list(out)

    def get_boolean(self, vrs):
        out = (c_int * len(vrs))()
        return self.lib.fmi2GetBoolean(self.c, _array(c_uint, vrs), len(vrs), out), [bool(x) for x in out]

    def get_string(self, vrs):
        out = (c_char_p * len(vrs))()
        status = self.lib.fmi2GetString(self.c, _array(c_uint, vrs), len(vrs), out)
        return status, [s.decode() if s is not None else None for s in out]

    def set_real(self, vrs, values):
        return self.lib.fmi2SetReal(self.c, _array(c_uint, vrs), len(vrs), _array(c_double, values))

    def set_integer(self, vrs, values):
        return self.lib.fmi2SetInteger(self.c, _array(c_uint, vrs), len(vrs), _array(c_int, values))

    def set_boolean(self, vrs, values):
        return self.lib.fmi2SetBoolean(self.c, _array(c_uint, vrs), len(vrs),
                                       _array(c_int, [int(bool(v)) for v in values]))

    def set_string(self, vrs, values):
        return self.lib.fmi2SetString(self.c, _array(c_uint, vrs), len(vrs),
                                      _array(c_char_p, [v.encode() for v in values]))

    # FMU state
    def get_state(self, state=None):
        s = c_void_p(state)
        return self.lib.fmi2GetFMUstate(self.c, byref(s)), s.value

    def set_state(self, state):
        return self.lib.fmi2SetFMUstate(self.c, state)

    def free_state(self, state):
        s = c_void_p(state)
        status = self.lib.fmi2FreeFMUstate(self.c, byref(s))
        return status, s.value

    def serialize(self, state):
        size = c_size_t()
        status = self.lib.fmi2SerializedFMUstateSize(self.c, state, byref(size))
        if status != OK:
            return status, None
        buffer = (c_char * size.value)()
        status = self.lib.fmi2SerializeFMUstate(self.c, state, buffer, size.value)
        return status, bytes(buffer)

    def deserialize(self, data):
        s = c_void_p()
        buffer = (c_char * len(data)).from_buffer_copy(data)
        return self.lib.fmi2DeSerializeFMUstate(self.c, buffer, len(data), byref(s)), s.value
