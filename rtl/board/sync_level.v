// Clock-domain crossing of a quasi-static level (the board's data crosses in Cummings FIFOs):
`default_nettype none

// switches, a buffer-free flag. Two flip-flops.
module sync_level #(
  parameter W = 1
) (
  input  wire         clk,
  input  wire [W-1:0] d,
  output wire [W-1:0] q
);
  reg [W-1:0] m, s;
  always @(posedge clk) begin
    m <= d;
    s <= m;
  end
  assign q = s;
endmodule

`default_nettype wire
