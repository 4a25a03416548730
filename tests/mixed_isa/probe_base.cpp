// The probe compiled with the project flags (the x86-64 baseline).
#define PROBE_NAME probe_base
#include "probe_body.inc"
