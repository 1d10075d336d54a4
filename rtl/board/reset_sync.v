// Reset synchronizer: asserts asynchronously, releases on the second edge of clk after arst_n
// rises, so every flip-flop of a clock domain leaves reset in the same cycle.
`default_nettype none

module reset_sync (
  input  wire clk,
  input  wire arst_n,
  output wire rst_n
);
  reg [1:0] q;
  always @(posedge clk or negedge arst_n)
    if (!arst_n) q <= 2'b00;
    else q <= {q[0], 1'b1};
  assign rst_n = q[1];
endmodule

`default_nettype wire
