// Architecture 1 of the thesis (Table 4.1; docs/algorithm.md): 3x3 window, D = 32,
// primary line buffer "REG", data reuse 0.
module pu_arch1 #(
  parameter MAX_WIDTH = 1024
) (
  input  wire        clk,
  input  wire        rst,
  input  wire        start,
  input  wire [15:0] width,
  input  wire [15:0] height,
  input  wire [7:0]  threshold,
  output wire        busy,
  output wire        done,
  output wire [31:0] frame_count,
  output wire [31:0] stall_count,
  input  wire        l_empty,
  output wire        l_rinc,
  input  wire [31:0] l_rdata,
  input  wire        r_empty,
  output wire        r_rinc,
  input  wire [31:0] r_rdata,
  input  wire        o_full,
  output wire        o_winc,
  output wire [31:0] o_wdata
);
  stereo_pu #(.WIN(3), .DMAX(32), .LINEBUF("REG"), .REUSE(0), .MAX_WIDTH(MAX_WIDTH)) u_pu (
    .clk(clk), .rst(rst), .start(start), .width(width), .height(height), .threshold(threshold),
    .busy(busy), .done(done), .frame_count(frame_count), .stall_count(stall_count),
    .l_empty(l_empty), .l_rinc(l_rinc), .l_rdata(l_rdata),
    .r_empty(r_empty), .r_rinc(r_rinc), .r_rdata(r_rdata),
    .o_full(o_full), .o_winc(o_winc), .o_wdata(o_wdata));
endmodule
