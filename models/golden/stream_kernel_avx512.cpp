#define SVP_ISA avx512
#include "stream_kernel.inc"
