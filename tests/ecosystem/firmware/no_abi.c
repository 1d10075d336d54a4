/* An entry point but no ABI version: not built against the SDK. */
__attribute__((visibility("default"))) int stereovp_firmware_main(void) { return 0; }
