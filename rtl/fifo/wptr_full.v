// Write pointer and the registered full flag: full when the next Gray write pointer equals the
// synchronized read pointer with its two MSBs inverted (one wrap ahead). Full asserts on the write
// that fills the FIFO and clears only after the freed slot's read pointer has crossed over.
`default_nettype none

module wptr_full #(
  parameter ASIZE = 5
) (
  input  wire             wclk,
  input  wire             wrst_n,
  input  wire             winc,
  input  wire [ASIZE:0]   wq2_rptr,
  output reg              wfull,
  output wire [ASIZE-1:0] waddr,
  output reg  [ASIZE:0]   wptr
);
  reg  [ASIZE:0] wbin;
  wire [ASIZE:0] wbinnext  = wbin + {{ASIZE{1'b0}}, (winc & ~wfull)};
  wire [ASIZE:0] wgraynext = (wbinnext >> 1) ^ wbinnext;
  wire           wfull_val = (wgraynext == {~wq2_rptr[ASIZE:ASIZE-1], wq2_rptr[ASIZE-2:0]});

  assign waddr = wbin[ASIZE-1:0];

  always @(posedge wclk or negedge wrst_n)
    if (!wrst_n) {wbin, wptr} <= 0;
    else         {wbin, wptr} <= {wbinnext, wgraynext};

  always @(posedge wclk or negedge wrst_n)
    if (!wrst_n) wfull <= 1'b0;
    else         wfull <= wfull_val;
endmodule

`default_nettype wire
