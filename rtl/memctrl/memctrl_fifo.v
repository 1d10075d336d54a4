// The Cummings asynchronous FIFO of rtl/fifo with the two pointer-difference levels the controller's
// policies compare (the look-ahead read stop, request thresholds, fixed-priority lengths): the
// same submodules wired as rtl/fifo/async_fifo.v, plus
//   wlevel = wbin - gray2bin(wq2_rptr)   (write domain: models/fifo/ref_fifo.h wlevel())
//   rlevel = gray2bin(rq2_wptr) - rbin   (read domain: rlevel())
// where wbin = gray2bin(wptr) and rbin = gray2bin(rptr), so the pointer modules stay untouched.
`default_nettype none

module memctrl_fifo #(
  parameter DSIZE = 32,
  parameter ASIZE = 5
) (
  input  wire             wclk,
  input  wire             wrst_n,
  input  wire             winc,
  input  wire [DSIZE-1:0] wdata,
  output wire             wfull,
  output wire [ASIZE:0]   wlevel,
  input  wire             rclk,
  input  wire             rrst_n,
  input  wire             rinc,
  output wire [DSIZE-1:0] rdata,
  output wire             rempty,
  output wire [ASIZE:0]   rlevel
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

  function automatic [ASIZE:0] gray2bin(input [ASIZE:0] g);
    integer k;
    begin
      gray2bin[ASIZE] = g[ASIZE];
      for (k = ASIZE - 1; k >= 0; k = k - 1) gray2bin[k] = gray2bin[k + 1] ^ g[k];
    end
  endfunction

  assign wlevel = gray2bin(wptr) - gray2bin(wq2_rptr);
  assign rlevel = gray2bin(rq2_wptr) - gray2bin(rptr);
endmodule

`default_nettype wire
