// Read pointer (Gray) into the write clock domain through two flops.
`default_nettype none

module sync_r2w #(
  parameter ASIZE = 5
) (
  input  wire           wclk,
  input  wire           wrst_n,
  input  wire [ASIZE:0] rptr,
  output reg  [ASIZE:0] wq2_rptr
);
  reg [ASIZE:0] wq1_rptr;

  always @(posedge wclk or negedge wrst_n)
    if (!wrst_n) {wq2_rptr, wq1_rptr} <= 0;
    else         {wq2_rptr, wq1_rptr} <= {wq1_rptr, rptr};
endmodule

`default_nettype wire
