#define SVP_ISA generic
#include "sad_kernel.inc"
