// Read pointer (binary for addressing, Gray for crossing) and the registered empty flag, computed
// from the next Gray pointer: empty asserts on the read that empties the FIFO.
`default_nettype none

module rptr_empty #(
  parameter ASIZE = 5
) (
  input  wire             rclk,
  input  wire             rrst_n,
  input  wire             rinc,
  input  wire [ASIZE:0]   rq2_wptr,
  output reg              rempty,
  output wire [ASIZE-1:0] raddr,
  output reg  [ASIZE:0]   rptr
);
  reg  [ASIZE:0] rbin;
  wire [ASIZE:0] rbinnext  = rbin + {{ASIZE{1'b0}}, (rinc & ~rempty)};
  wire [ASIZE:0] rgraynext = (rbinnext >> 1) ^ rbinnext;
  wire           rempty_val = (rgraynext == rq2_wptr);

  assign raddr = rbin[ASIZE-1:0];

  always @(posedge rclk or negedge rrst_n)
    if (!rrst_n) {rbin, rptr} <= 0;
    else         {rbin, rptr} <= {rbinnext, rgraynext};

  always @(posedge rclk or negedge rrst_n)
    if (!rrst_n) rempty <= 1'b1;
    else         rempty <= rempty_val;
endmodule

`default_nettype wire
