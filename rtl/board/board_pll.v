// The board's clock generator: a vendor-neutral placeholder for the Cyclone II PLLs (ALTPLL).
// The thesis (§4.1) used one PLL for the PU, the SRAM controller and the camera clocks; the VGA
// pixel clock comes from the 28.63636 MHz oscillator. The ratios are the platform's defaults
// (docs/platform.md: clocks.sram_mhz 50, pu_mhz 10, camera.xclkin_mhz 25, vga_mhz 25.175):
//   c_mem  = iCLK_50 * MEM_MUL  / MEM_DIV   50 MHz   controller, FIFO ports, SSRAM (oSRAM_CLK)
//   c_pu   = iCLK_50 * PU_MUL   / PU_DIV    10 MHz   processing unit
//   c_xclk = iCLK_50 * XCLK_MUL / XCLK_DIV  25 MHz   D5M XCLKIN (the sensor PLL makes PIXCLK from it)
//   c_vga  = iCLK_28 * VGA_MUL  / VGA_DIV   25.1748 MHz = (315/11 MHz) * 80/91, VGA's 25.175
// For Quartus, replace this module by one of the same name and ports holding two ALTPLLs, u_pll50
// (c0 c_mem, c1 c_pu, c2 c_xclk) and u_pll28 (c0 c_vga), as de2_70/de2_70.sdc names them
// (docs/board.md, "Steps to the board"); synthesis here keeps it a black box (a PLL is a
// dedicated block: no LEs, as in the thesis' counts).
// Simulation: an ideal PLL, free-running at the nominal periods, locked after LOCK_CYCLES input
// cycles. The whole-system run (`stereovp run --board rtl`) does not use it: with
// STEREOVP_SIM_CLOCKS de2_70_top takes the four clocks from the harness, which schedules their
// edges at the configured frequencies like every other clock of the platform.
`default_nettype none

`ifdef SYNTHESIS
(* blackbox *)
`endif
module board_pll #(
  parameter MEM_MUL  = 1,  parameter MEM_DIV  = 1,
  parameter PU_MUL   = 1,  parameter PU_DIV   = 5,
  parameter XCLK_MUL = 1,  parameter XCLK_DIV = 2,
  parameter VGA_MUL  = 80, parameter VGA_DIV  = 91,
  parameter LOCK_CYCLES = 16
) (
  input  wire inclk50,  // iCLK_50
  input  wire inclk28,  // iCLK_28
  input  wire areset,   // active high (KEY[0] pressed)
  output wire c_mem,
  output wire c_pu,
  output wire c_xclk,
  output wire c_vga,
  output wire locked
);
`ifndef SYNTHESIS
  // Periods in ps of the nominal inputs (50 MHz and 315/11 MHz).
  localparam real T50 = 20000.0;
  localparam real T28 = 1.0e6 * 11.0 / 315.0;
  // Lock: LOCK_CYCLES edges of each input after the reset is released.
  reg [$clog2(LOCK_CYCLES + 1)-1:0] n50 = 0, n28 = 0;
  always @(posedge inclk50 or posedge areset)
    if (areset) n50 <= 0;
    else if (n50 != LOCK_CYCLES[$clog2(LOCK_CYCLES + 1)-1:0]) n50 <= n50 + 1'b1;
  always @(posedge inclk28 or posedge areset)
    if (areset) n28 <= 0;
    else if (n28 != LOCK_CYCLES[$clog2(LOCK_CYCLES + 1)-1:0]) n28 <= n28 + 1'b1;
  wire lk = (n50 == LOCK_CYCLES[$clog2(LOCK_CYCLES + 1)-1:0]) &&
            (n28 == LOCK_CYCLES[$clog2(LOCK_CYCLES + 1)-1:0]);
  reg mem_q = 1'b0, pu_q = 1'b0, xclk_q = 1'b0, vga_q = 1'b0;
  always #(T50 * MEM_DIV / MEM_MUL / 2.0) mem_q <= lk & ~mem_q;
  always #(T50 * PU_DIV / PU_MUL / 2.0) pu_q <= lk & ~pu_q;
  always #(T50 * XCLK_DIV / XCLK_MUL / 2.0) xclk_q <= lk & ~xclk_q;
  always #(T28 * VGA_DIV / VGA_MUL / 2.0) vga_q <= lk & ~vga_q;

  assign c_mem = mem_q;  // low until locked, then free-running
  assign c_pu = pu_q;
  assign c_xclk = xclk_q;
  assign c_vga = vga_q;
  assign locked = lk;
`endif
endmodule

`default_nettype wire
