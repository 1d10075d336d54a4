// Dual-port FIFO storage: synchronous write on wclk when enabled and not full, asynchronous read
// (the word at raddr is always presented: first-word fall-through).
`default_nettype none

module fifomem #(
  parameter DSIZE = 32,
  parameter ASIZE = 5
) (
  input  wire             wclk,
  input  wire             wclken,
  input  wire             wfull,
  input  wire [ASIZE-1:0] waddr,
  input  wire [DSIZE-1:0] wdata,
  input  wire [ASIZE-1:0] raddr,
  output wire [DSIZE-1:0] rdata
);
  localparam DEPTH = 1 << ASIZE;
  reg [DSIZE-1:0] mem [0:DEPTH-1];

  assign rdata = mem[raddr];

  always @(posedge wclk)
    if (wclken && !wfull) mem[waddr] <= wdata;
endmodule

`default_nettype wire
