/* The smallest FMI 2.0 co-simulation FMU that does the pressure adapter's arithmetic: the floor
 * against which benches/call_cycle.rs measures the export layer's per-call cost. It checks the
 * component pointer and the value references, and nothing else (no state machine, no ranges, no
 * logging): what a C FMU written for speed alone would do. Built by build.rs; never shipped.
 * The typedefs are those of fmi2TypesPlatform.h / fmi2FunctionTypes.h, written out here. */
#include <stdlib.h>
#include <stddef.h>

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef int fmi2Status; /* fmi2OK = 0, fmi2Error = 3 */

/* Value references as in pressure_adapter: p1, p2, p_load_in (inputs), p_load, pa, pb. */
enum { P1, P2, P_LOAD_IN, P_LOAD, PA, PB, AREA_RATIO, P_S, P_T, N_VARS };

typedef struct {
    fmi2Real r[N_VARS];
} Instance;

static void outputs(Instance *m) {
    m->r[P_LOAD] = m->r[P1] - m->r[AREA_RATIO] * m->r[P2];
    m->r[PA] = m->r[P_T] + 0.5 * (m->r[P_S] - m->r[P_T] + m->r[P_LOAD_IN]);
    m->r[PB] = m->r[P_T] + 0.5 * (m->r[P_S] - m->r[P_T] - m->r[P_LOAD_IN]);
}

fmi2Component fmi2Instantiate(fmi2String name, int type, fmi2String guid, fmi2String resources,
                              const void *functions, fmi2Boolean visible, fmi2Boolean logging) {
    (void)name; (void)type; (void)guid; (void)resources; (void)functions; (void)visible;
    (void)logging;
    Instance *m = calloc(1, sizeof(Instance));
    if (m) {
        m->r[AREA_RATIO] = 1.0;
        m->r[P_S] = 21e6;
        outputs(m);
    }
    return m;
}

void fmi2FreeInstance(fmi2Component c) { free(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_defined, fmi2Real tol,
                               fmi2Real start, fmi2Boolean stop_defined, fmi2Real stop) {
    (void)tol_defined; (void)tol; (void)start; (void)stop_defined; (void)stop;
    return c ? 0 : 3;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) { return c ? 0 : 3; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { return c ? 0 : 3; }

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                       const fmi2Real value[]) {
    Instance *m = c;
    if (!m) return 3;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= N_VARS) return 3;
        m->r[vr[i]] = value[i];
    }
    outputs(m); /* the outputs are direct feedthrough of the inputs, as in pressure_adapter */
    return 0;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                       fmi2Real value[]) {
    Instance *m = c;
    if (!m) return 3;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= N_VARS) return 3;
        value[i] = m->r[vr[i]];
    }
    return 0;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_set_prior) {
    (void)t; (void)no_set_prior;
    if (!c || !(h > 0.0)) return 3;
    outputs(c);
    return 0;
}

/* The rest of the FMI 2.0 co-simulation API, so that the host's one loader
 * (tests/fmi-host/src/cabi.rs) resolves this library like any FMU: not supported, fmi2Error. */
fmi2Status fmi2Terminate(fmi2Component c) { return c ? 0 : 3; }
fmi2Status fmi2Reset(fmi2Component c) { (void)c; return 3; }
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, int v[]) {
    (void)c; (void)vr; (void)n; (void)v; return 3;
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          const int v[]) {
    (void)c; (void)vr; (void)n; (void)v; return 3;
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          fmi2Boolean v[]) {
    (void)c; (void)vr; (void)n; (void)v; return 3;
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          const fmi2Boolean v[]) {
    (void)c; (void)vr; (void)n; (void)v; return 3;
}
fmi2Status fmi2GetFMUstate(fmi2Component c, void **s) { (void)c; (void)s; return 3; }
fmi2Status fmi2SetFMUstate(fmi2Component c, void *s) { (void)c; (void)s; return 3; }
fmi2Status fmi2FreeFMUstate(fmi2Component c, void **s) { (void)c; (void)s; return 3; }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, void *s, size_t *n) {
    (void)c; (void)s; (void)n; return 3;
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, void *s, char b[], size_t n) {
    (void)c; (void)s; (void)b; (void)n; return 3;
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const char b[], size_t n, void **s) {
    (void)c; (void)b; (void)n; (void)s; return 3;
}
fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return 3; }
