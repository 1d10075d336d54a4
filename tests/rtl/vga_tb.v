// Test top for the VGA equivalence test (vga_equiv_test.cpp): the VGA controller behind its
// async FIFO (rtl/fifo), as the board wires them; the test writes the FIFO on the controller's
// clock and watches the read edges and the DAC pins on the pixel clock. One reset for both sides.
`default_nettype none

module vga_tb #(
  parameter ASIZE           = 5,   // FIFO depth 2**ASIZE
  parameter NUM_DISPARITIES = 64,
  parameter RESET_LINE      = 480
) (
  input  wire        wclk,
  input  wire        rclk,
  input  wire        rst_n,
  input  wire        winc,
  input  wire [31:0] wdata,
  output wire        wfull,
  input  wire [1:0]  mode,
  input  wire        video_en,
  output wire        rinc,
  output wire        rempty,
  output wire [31:0] rdata,
  output wire [1:0]  frame_mode,
  output wire        underflow,
  output wire        frame_done,
  output wire        vga_clk,
  output wire        vga_hs,
  output wire        vga_vs,
  output wire        vga_blank_n,
  output wire        vga_sync_n,
  output wire [9:0]  vga_r,
  output wire [9:0]  vga_g,
  output wire [9:0]  vga_b
);
  async_fifo #(.DSIZE(32), .ASIZE(ASIZE)) u_fifo (
    .wclk(wclk), .wrst_n(rst_n), .winc(winc), .wdata(wdata), .wfull(wfull),
    .rclk(rclk), .rrst_n(rst_n), .rinc(rinc), .rdata(rdata), .rempty(rempty));
  vga_ctrl #(.NUM_DISPARITIES(NUM_DISPARITIES), .RESET_LINE(RESET_LINE)) u_vga (
    .clk(rclk), .rst_n(rst_n), .rdata(rdata), .rempty(rempty), .rinc(rinc),
    .mode(mode), .video_en(video_en), .frame_mode(frame_mode), .underflow(underflow),
    .frame_done(frame_done), .vga_clk(vga_clk), .vga_hs(vga_hs), .vga_vs(vga_vs),
    .vga_blank_n(vga_blank_n), .vga_sync_n(vga_sync_n), .vga_r(vga_r), .vga_g(vga_g), .vga_b(vga_b));
endmodule

`default_nettype wire
