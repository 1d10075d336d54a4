// Clock-domain crossing of a control pulse (the board's data crosses in Cummings FIFOs).
`default_nettype none

// A single-cycle pulse of the source domain to a single-cycle pulse of the destination domain:
// toggle, two-flop synchronizer, edge detect. Pulses must be further apart than three
// destination cycles (camera frame starts are milliseconds apart).
module sync_pulse (
  input  wire src_clk,
  input  wire src_rst_n,  // asynchronous, active low
  input  wire src_pulse,
  input  wire dst_clk,
  input  wire dst_rst_n,  // synchronous, active low (the controller's reset)
  output wire dst_pulse
);
  reg tgl;
  always @(posedge src_clk or negedge src_rst_n)
    if (!src_rst_n) tgl <= 1'b0;
    else tgl <= tgl ^ src_pulse;
  reg [2:0] s;
  always @(posedge dst_clk)
    if (!dst_rst_n) s <= 3'b000;
    else s <= {s[1:0], tgl};
  assign dst_pulse = s[2] ^ s[1];
endmodule

`default_nettype wire
