// The FPGA top of the DE2-70 stereo system (thesis Fig 3.1), with the board's pin names (Terasic's
// DE2-70 pin table; rtl/board/de2_70/de2_70.qsf assigns every port below):
//
//   D5M left  (GPIO_1) -> camera interface -> FIFO W0 \                     / R0 FIFO -> PU (left)
//   D5M right (GPIO_0) -> camera interface -> FIFO W1  -> memory controller -> R1 FIFO -> PU (right)
//   PU disparity                           -> FIFO W2 /   <-> SSRAM pins    \ R2 FIFO -> VGA -> DAC
//
// Clocks (board_pll.v): c_mem 50 MHz (controller, SSRAM, the FIFOs' controller sides), c_pu
// 10 MHz, c_xclk 25 MHz (the sensors' XCLKIN; each D5M returns its PIXCLK), c_vga 25.175 MHz.
// With STEREOVP_SIM_CLOCKS (the Verilated whole-system run) the four PLL outputs are input ports
// driven by the harness instead; the board's pin list is the one without it.
// Switches and keys: KEY[0] resets the system (active low); SW[7:0] is the SIM threshold T
// (thesis §3.2.2: "set through the switches"). LEDG[0] shows the PLL lock, LEDG[1] a busy PU.
`default_nettype none

module de2_70_top #(
  parameter ARCH       = 5,    // processing unit architecture 1..5 (rtl/pu/pu_arch.v)
  parameter LINE_WIDTH = 640,  // pixels per line: the PU's line buffers (thesis: fixed 640)
  parameter LINES      = 480,
  parameter FIFO_ASIZE = 5     // 2**FIFO_ASIZE words per FIFO (thesis: 32)
) (
  // Oscillators
  input  wire        iCLK_50,
  input  wire        iCLK_28,
`ifdef STEREOVP_SIM_CLOCKS
  input  wire        sim_clk_mem,
  input  wire        sim_clk_pu,
  input  wire        sim_clk_xclk,
  input  wire        sim_clk_vga,
`endif
  // Push buttons (active low), switches, LEDs
  input  wire [3:0]  iKEY,
  input  wire [17:0] iSW,
  output wire [8:0]  oLEDG,
  output wire [17:0] oLEDR,
  // Expansion headers: right camera on GPIO_0, left camera on GPIO_1
  inout  wire [31:0] GPIO_0,
  input  wire        GPIO_CLKIN_N0,
  output wire        GPIO_CLKOUT_N0,
  inout  wire [31:0] GPIO_1,
  input  wire        GPIO_CLKIN_N1,
  output wire        GPIO_CLKOUT_N1,
  // Pipelined synchronous SSRAM, 512K x 32 (+4 parity bits, unused)
  output wire [18:0] oSRAM_A,
  inout  wire [31:0] SRAM_DQ,
  output wire        oSRAM_ADSC_N,
  output wire        oSRAM_ADSP_N,
  output wire        oSRAM_ADV_N,
  output wire [3:0]  oSRAM_BE_N,
  output wire        oSRAM_CE1_N,
  output wire        oSRAM_CE2,
  output wire        oSRAM_CE3_N,
  output wire        oSRAM_CLK,
  output wire        oSRAM_GW_N,
  output wire        oSRAM_OE_N,
  output wire        oSRAM_WE_N,
  // VGA DAC (ADV7123, 10 bits per colour)
  output wire [9:0]  oVGA_R,
  output wire [9:0]  oVGA_G,
  output wire [9:0]  oVGA_B,
  output wire        oVGA_CLOCK,
  output wire        oVGA_HS,
  output wire        oVGA_VS,
  output wire        oVGA_BLANK_N,
  output wire        oVGA_SYNC_N
);
  // ---------------------------------------------------------------- clocks and resets
  wire clk_mem, clk_pu, clk_xclk, clk_vga, pll_locked;
`ifdef STEREOVP_SIM_CLOCKS
  assign clk_mem = sim_clk_mem;
  assign clk_pu = sim_clk_pu;
  assign clk_xclk = sim_clk_xclk;
  assign clk_vga = sim_clk_vga;
  assign pll_locked = 1'b1;
  wire unused_osc = iCLK_50 ^ iCLK_28;
`else
  board_pll u_pll (
    .inclk50(iCLK_50), .inclk28(iCLK_28), .areset(~iKEY[0]),
    .c_mem(clk_mem), .c_pu(clk_pu), .c_xclk(clk_xclk), .c_vga(clk_vga), .locked(pll_locked));
`endif
  wire arst_n = iKEY[0] & pll_locked;
  wire mem_rst_n, pu_rst_n, vga_rst_n;
  reset_sync u_rst_mem (.clk(clk_mem), .arst_n(arst_n), .rst_n(mem_rst_n));
  reset_sync u_rst_pu  (.clk(clk_pu),  .arst_n(arst_n), .rst_n(pu_rst_n));
  reset_sync u_rst_vga (.clk(clk_vga), .arst_n(arst_n), .rst_n(vga_rst_n));

  // ---------------------------------------------------------------- cameras
  wire [1:0]  cam_pixclk, cam_fval, cam_lval, cam_sdata;
  wire [11:0] cam_d [0:1];
  d5m_header u_hdr_left (
    .gpio(GPIO_1), .clkin_n(GPIO_CLKIN_N1), .clkout_n(GPIO_CLKOUT_N1),
    .pixclk(cam_pixclk[0]), .fval(cam_fval[0]), .lval(cam_lval[0]), .d(cam_d[0]),
    .xclkin(clk_xclk), .reset_n(arst_n), .trigger(1'b1),
    .sclk_oe(1'b0), .sdata_oe(1'b0), .sdata_in(cam_sdata[0]));
  d5m_header u_hdr_right (
    .gpio(GPIO_0), .clkin_n(GPIO_CLKIN_N0), .clkout_n(GPIO_CLKOUT_N0),
    .pixclk(cam_pixclk[1]), .fval(cam_fval[1]), .lval(cam_lval[1]), .d(cam_d[1]),
    .xclkin(clk_xclk), .reset_n(arst_n), .trigger(1'b1),
    .sclk_oe(1'b0), .sdata_oe(1'b0), .sdata_in(cam_sdata[1]));

  // ---------------------------------------------------------------- processing unit and its FIFOs
  // R0/R1: controller -> PU (left, right pixel words); W2: PU -> controller (disparity words).
  wire        r0_winc, r1_winc, r0_wfull, r1_wfull, w2_rinc, w2_rempty;
  wire [31:0] r0_wdata, r1_wdata, w2_rdata;
  wire        l_empty, r_empty, l_rinc, r_rinc, o_full, o_winc;
  wire [31:0] l_rdata, r_rdata, o_wdata;
  async_fifo #(.DSIZE(32), .ASIZE(FIFO_ASIZE)) u_fifo_r0 (
    .wclk(clk_mem), .wrst_n(mem_rst_n), .winc(r0_winc), .wdata(r0_wdata), .wfull(r0_wfull),
    .rclk(clk_pu), .rrst_n(pu_rst_n), .rinc(l_rinc), .rdata(l_rdata), .rempty(l_empty));
  async_fifo #(.DSIZE(32), .ASIZE(FIFO_ASIZE)) u_fifo_r1 (
    .wclk(clk_mem), .wrst_n(mem_rst_n), .winc(r1_winc), .wdata(r1_wdata), .wfull(r1_wfull),
    .rclk(clk_pu), .rrst_n(pu_rst_n), .rinc(r_rinc), .rdata(r_rdata), .rempty(r_empty));
  async_fifo #(.DSIZE(32), .ASIZE(FIFO_ASIZE)) u_fifo_w2 (
    .wclk(clk_pu), .wrst_n(pu_rst_n), .winc(o_winc), .wdata(o_wdata), .wfull(o_full),
    .rclk(clk_mem), .rrst_n(mem_rst_n), .rinc(w2_rinc), .rdata(w2_rdata), .rempty(w2_rempty));

  // The threshold switches, brought into the PU's clock domain (quasi-static: two flops suffice).
  reg [7:0] t_meta, t_pu;
  always @(posedge clk_pu) begin
    t_meta <= iSW[7:0];
    t_pu <= t_meta;
  end
  wire        pu_busy, pu_done, pu_start;
  wire [31:0] pu_frames, pu_stalls;
  pu_arch #(.ARCH(ARCH), .MAX_WIDTH(LINE_WIDTH)) u_pu (
    .clk(clk_pu), .rst(~pu_rst_n), .start(pu_start),
    .width(LINE_WIDTH[15:0]), .height(LINES[15:0]), .threshold(t_pu),
    .busy(pu_busy), .done(pu_done), .frame_count(pu_frames), .stall_count(pu_stalls),
    .l_empty(l_empty), .l_rinc(l_rinc), .l_rdata(l_rdata),
    .r_empty(r_empty), .r_rinc(r_rinc), .r_rdata(r_rdata),
    .o_full(o_full), .o_winc(o_winc), .o_wdata(o_wdata));

  // ---------------------------------------------------------------- pending blocks
  // The camera interfaces (rtl/camif), the memory controller with the SSRAM pin interface
  // (rtl/memctrl) and the VGA controller (rtl/vga) are integrated here as they land; until then
  // the controller ports are idle, the SSRAM deselected and the DAC blanked.
  assign pu_start = 1'b0;
  assign r0_winc = 1'b0;
  assign r1_winc = 1'b0;
  assign r0_wdata = 32'd0;
  assign r1_wdata = 32'd0;
  assign w2_rinc = 1'b0;
  assign oSRAM_A = 19'd0;
  assign SRAM_DQ = 32'bz;
  assign oSRAM_ADSC_N = 1'b1;
  assign oSRAM_ADSP_N = 1'b1;
  assign oSRAM_ADV_N = 1'b1;
  assign oSRAM_BE_N = 4'hf;
  assign oSRAM_CE1_N = 1'b1;
  assign oSRAM_CE2 = 1'b0;
  assign oSRAM_CE3_N = 1'b1;
  assign oSRAM_CLK = clk_mem;
  assign oSRAM_GW_N = 1'b1;
  assign oSRAM_OE_N = 1'b1;
  assign oSRAM_WE_N = 1'b1;
  assign oVGA_R = 10'd0;
  assign oVGA_G = 10'd0;
  assign oVGA_B = 10'd0;
  assign oVGA_CLOCK = ~clk_vga;
  assign oVGA_HS = 1'b1;
  assign oVGA_VS = 1'b1;
  assign oVGA_BLANK_N = 1'b0;
  assign oVGA_SYNC_N = 1'b0;

  // ---------------------------------------------------------------- status
  assign oLEDG = {7'd0, pu_busy, pll_locked};
  assign oLEDR = iSW;
  /* verilator lint_off UNUSEDSIGNAL */
  wire unused = ^{iKEY[3:1], cam_pixclk, cam_fval, cam_lval, cam_sdata, cam_d[0], cam_d[1],
                  r0_wfull, r1_wfull, w2_rempty, w2_rdata, pu_done, pu_frames, pu_stalls,
                  vga_rst_n, SRAM_DQ};
  /* verilator lint_on UNUSEDSIGNAL */
endmodule

`default_nettype wire
