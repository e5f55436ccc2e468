/* A minimal FMI 2.0 Co-Simulation FMU in C for the master's own tests and benchmark (built by build.rs
 * into OUT_DIR; the tests package it with a modelDescription.xml they write).
 *
 * Variables (value references):
 *   Real    0 u (input)   1 y (output)   2 t_event (parameter)   3 max_step (parameter)
 *   Integer 0 mode (parameter)          1 rejected (output, not part of the FMU state)
 * mode 0: y = u, nothing else (the no-op FMU of the overhead benchmark)
 * mode 1: fmi2Discard (not terminated) for a step across t_event longer than max_step
 * mode 2: fmi2Error, with a formatted log message, for the step across t_event
 * mode 3: fmi2Discard + fmi2Terminated at t_event (fmi2LastSuccessfulTime = t_event)
 * mode 4: as mode 2, but fmi2SetupExperiment resets t_event to its default, as FMUs that
 *         (re)initialize their parameters there do: t_event counts only if set after it
 * mode 5: fmi2GetFMUstate is not free of side effects, as in FMUs whose state capture disturbs
 *         their solver: y = t + (number of fmi2GetFMUstate calls so far)
 * Get/SetFMUstate copy {time, u, y}. */
#include <stddef.h>
#include <string.h>

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef void *(*fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*fmi2CallbackFreeMemory)(void *);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);
typedef struct {
    fmi2CallbackLogger logger;
    fmi2CallbackAllocateMemory allocateMemory;
    fmi2CallbackFreeMemory freeMemory;
    fmi2StepFinished stepFinished;
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

#define EXPORT __attribute__((visibility("default")))

typedef struct {
    double time, u, y;
} State;

typedef struct {
    State s;
    double t_event, max_step;
    int mode, rejected, terminated, captures;
    double last_successful;
    fmi2CallbackFunctions cb;
    char name[64];
} Instance;

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                                     const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean logging) {
    Instance *c;
    (void)guid; (void)resources; (void)visible; (void)logging;
    if (type != fmi2CoSimulation || cb == NULL || cb->allocateMemory == NULL || name == NULL) return NULL;
    c = (Instance *)cb->allocateMemory(1, sizeof(Instance));
    if (c == NULL) return NULL;
    c->cb = *cb;
    strncpy(c->name, name, sizeof c->name - 1);
    c->t_event = 1e300;
    c->max_step = 1e300;
    return c;
}

EXPORT void fmi2FreeInstance(fmi2Component c) {
    Instance *i = (Instance *)c;
    if (i != NULL && i->cb.freeMemory != NULL) i->cb.freeMemory(i);
}

EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]) {
    (void)c; (void)on; (void)n; (void)cat;
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolDef, fmi2Real tol, fmi2Real start,
                                      fmi2Boolean stopDef, fmi2Real stop) {
    Instance *i = (Instance *)c;
    (void)tolDef; (void)tol; (void)stopDef; (void)stop;
    i->s.time = start;
    if (i->mode == 4) i->t_event = 1e300;
    return fmi2OK;
}

EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2Reset(fmi2Component c) { (void)c; return fmi2OK; }

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Instance *i = (Instance *)c;
    size_t k;
    for (k = 0; k < n; k++) {
        switch (vr[k]) {
        case 0: v[k] = i->s.u; break;
        case 1: v[k] = i->mode == 0 ? i->s.u : i->s.y; break;
        case 2: v[k] = i->t_event; break;
        case 3: v[k] = i->max_step; break;
        default: return fmi2Error;
        }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Instance *i = (Instance *)c;
    size_t k;
    for (k = 0; k < n; k++) {
        switch (vr[k]) {
        case 0: i->s.u = v[k]; break;
        case 2: i->t_event = v[k]; break;
        case 3: i->max_step = v[k]; break;
        default: return fmi2Error;
        }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    Instance *i = (Instance *)c;
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] == 0) v[k] = i->mode;
        else if (vr[k] == 1) v[k] = i->rejected;
        else return fmi2Error;
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    Instance *i = (Instance *)c;
    size_t k;
    for (k = 0; k < n; k++) {
        if (vr[k] == 0) i->mode = v[k];
        else return fmi2Error;
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    (void)c; (void)vr; (void)v;
    return n == 0 ? fmi2OK : fmi2Error;
}
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    (void)c; (void)vr; (void)v;
    return n == 0 ? fmi2OK : fmi2Error;
}
EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    (void)c; (void)vr; (void)v;
    return n == 0 ? fmi2OK : fmi2Error;
}
EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    (void)c; (void)vr; (void)v;
    return n == 0 ? fmi2OK : fmi2Error;
}

EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state) {
    Instance *i = (Instance *)c;
    if (i->mode == 5) i->captures++;
    if (*state == NULL) *state = i->cb.allocateMemory(1, sizeof(State));
    if (*state == NULL) return fmi2Error;
    memcpy(*state, &i->s, sizeof(State));
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
    Instance *i = (Instance *)c;
    if (state == NULL) return fmi2Error;
    memcpy(&i->s, state, sizeof(State));
    return fmi2OK;
}
EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state) {
    Instance *i = (Instance *)c;
    if (*state != NULL) i->cb.freeMemory(*state);
    *state = NULL;
    return fmi2OK;
}
EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) {
    (void)c; (void)s; *n = sizeof(State); return fmi2OK;
}
EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) {
    (void)c;
    if (n < sizeof(State)) return fmi2Error;
    memcpy(b, s, sizeof(State));
    return fmi2OK;
}
EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) {
    if (n < sizeof(State)) return fmi2Error;
    if (fmi2GetFMUstate(c, s) != fmi2OK) return fmi2Error;
    memcpy(*s, b, sizeof(State));
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference a[], size_t na,
                                               const fmi2ValueReference b[], size_t nb, const fmi2Real x[],
                                               fmi2Real y[]) {
    (void)c; (void)a; (void)na; (void)b; (void)nb; (void)x; (void)y;
    return fmi2Error;
}
EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                              const fmi2Integer o[], const fmi2Real v[]) {
    (void)c; (void)vr; (void)n; (void)o; (void)v;
    return fmi2Error;
}
EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                               const fmi2Integer o[], fmi2Real v[]) {
    (void)c; (void)vr; (void)n; (void)o; (void)v;
    return fmi2Error;
}

EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior) {
    Instance *i = (Instance *)c;
    int crosses = t < i->t_event - 1e-12 && i->t_event - 1e-12 < t + h;
    (void)noSetPrior;
    if (i->mode == 1 && crosses && h > i->max_step + 1e-12) {
        i->rejected++;
        return fmi2Discard;
    }
    if ((i->mode == 2 || i->mode == 4) && crosses) {
        if (i->cb.logger != NULL)
            i->cb.logger(i->cb.componentEnvironment, i->name, fmi2Error, "logStatusError",
                         "failing at t = %g as configured (mode %d, %s)", i->t_event, i->mode, "on purpose");
        return fmi2Error;
    }
    if (i->mode == 3 && crosses) {
        i->s.time = i->t_event;
        i->s.y = i->t_event;
        i->last_successful = i->t_event;
        i->terminated = 1;
        return fmi2Discard;
    }
    i->s.time = t + h;
    i->last_successful = t + h;
    if (i->mode != 0) i->s.y = t + h + (i->mode == 5 ? i->captures : 0);
    return fmi2OK;
}

EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }
EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *v) {
    (void)c; (void)s; *v = fmi2OK; return fmi2OK;
}
EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *v) {
    Instance *i = (Instance *)c;
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *v = i->last_successful;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *v) {
    (void)c; (void)s; (void)v; return fmi2Discard;
}
EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *v) {
    Instance *i = (Instance *)c;
    if (s != fmi2Terminated) return fmi2Discard;
    *v = i->terminated;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *v) {
    (void)c; (void)s; (void)v; return fmi2Discard;
}
