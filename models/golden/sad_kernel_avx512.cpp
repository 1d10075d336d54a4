#define SVP_ISA avx512
#include "sad_kernel.inc"
