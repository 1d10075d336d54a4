#define SVP_ISA avx2
#include "stream_kernel.inc"
