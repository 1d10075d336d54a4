// Clock-domain crossing of a quasi-static level (the board's data crosses in Cummings FIFOs):
`default_nettype none

// switches, a buffer-free flag. STAGES flip-flops (two, or three where the model's synchronizer
// has three: the PU's start).
module sync_level #(
  parameter W      = 1,
  parameter STAGES = 2
) (
  input  wire         clk,
  input  wire [W-1:0] d,
  output wire [W-1:0] q
);
  reg [W*STAGES-1:0] s;  // stage k in bits [k*W +: W], stage 0 first
  always @(posedge clk) s <= {s[W*STAGES-1-W:0], d};
  assign q = s[W*STAGES-1 -: W];
endmodule

`default_nettype wire
