/* Built with the SDK header but without an entry point. */
#include <stereovp/firmware.h>

int some_other_function(void) { return 0; }
