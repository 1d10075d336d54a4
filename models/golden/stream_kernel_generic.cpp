#define SVP_ISA generic
#include "stream_kernel.inc"
