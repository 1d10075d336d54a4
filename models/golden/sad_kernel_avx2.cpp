#define SVP_ISA avx2
#include "sad_kernel.inc"
