// The probe compiled again in the test executable's own translation unit (project flags).
#define PROBE_NAME probe_main
#include "probe_body.inc"
