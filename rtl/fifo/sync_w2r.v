// Write pointer (Gray) into the read clock domain through two flops.
`default_nettype none

module sync_w2r #(
  parameter ASIZE = 5
) (
  input  wire           rclk,
  input  wire           rrst_n,
  input  wire [ASIZE:0] wptr,
  output reg  [ASIZE:0] rq2_wptr
);
  reg [ASIZE:0] rq1_wptr;

  always @(posedge rclk or negedge rrst_n)
    if (!rrst_n) {rq2_wptr, rq1_wptr} <= 0;
    else         {rq2_wptr, rq1_wptr} <= {rq1_wptr, wptr};
endmodule

`default_nettype wire
