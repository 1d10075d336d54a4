// Asynchronous FIFO in the style of C. E. Cummings, "Simulation and Synthesis Techniques for
// Asynchronous FIFO Design", SNUG 2002 (thesis §3.1.2, ref [30]): Gray-coded pointers with one
// extra wrap bit, two-flop synchronizers, full/empty registered from the next pointer, first-word
// fall-through read data. Twin of models/fifo/async_fifo.h (tests/fifo/test_fifo_cosim.cpp).
`default_nettype none

module async_fifo #(
  parameter DSIZE = 32,  // data bits
  parameter ASIZE = 5    // address bits: 2**ASIZE words (thesis: 32)
) (
  input  wire             wclk,
  input  wire             wrst_n,
  input  wire             winc,
  input  wire [DSIZE-1:0] wdata,
  output wire             wfull,
  input  wire             rclk,
  input  wire             rrst_n,
  input  wire             rinc,
  output wire [DSIZE-1:0] rdata,
  output wire             rempty
);
  wire [ASIZE-1:0] waddr, raddr;
  wire [ASIZE:0]   wptr, rptr, wq2_rptr, rq2_wptr;

  sync_r2w #(.ASIZE(ASIZE)) u_sync_r2w (.wclk(wclk), .wrst_n(wrst_n), .rptr(rptr), .wq2_rptr(wq2_rptr));
  sync_w2r #(.ASIZE(ASIZE)) u_sync_w2r (.rclk(rclk), .rrst_n(rrst_n), .wptr(wptr), .rq2_wptr(rq2_wptr));

  fifomem #(.DSIZE(DSIZE), .ASIZE(ASIZE)) u_fifomem (
    .wclk(wclk), .wclken(winc), .wfull(wfull), .waddr(waddr), .wdata(wdata),
    .raddr(raddr), .rdata(rdata));

  rptr_empty #(.ASIZE(ASIZE)) u_rptr_empty (
    .rclk(rclk), .rrst_n(rrst_n), .rinc(rinc), .rq2_wptr(rq2_wptr),
    .rempty(rempty), .raddr(raddr), .rptr(rptr));

  wptr_full #(.ASIZE(ASIZE)) u_wptr_full (
    .wclk(wclk), .wrst_n(wrst_n), .winc(winc), .wq2_rptr(wq2_rptr),
    .wfull(wfull), .waddr(waddr), .wptr(wptr));
endmodule

`default_nettype wire
