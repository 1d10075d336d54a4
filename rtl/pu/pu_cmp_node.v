// One node of the binary comparator tree (thesis Fig. 4.5: log2 DMAX levels of these, built in
// stereo_pu). Keeps the smaller key; on equal keys the left input, which always covers the smaller
// disparities, wins. With key = {invalid, SAD, WIN*WIN - SIM} this is exactly the spec's tie rule:
// smallest SAD, then largest SIM, then smallest d. The index grows by one bit per level: the new
// top bit says which child won.
module pu_cmp_node #(
  parameter KW = 17,
  parameter IW = 1,    // index bits of each child's subtree (0 at the leaves)
  parameter IWP = (IW == 0) ? 1 : IW
) (
  input  wire [KW-1:0]       ka,
  input  wire [KW-1:0]       kb,
  /* verilator lint_off UNUSEDSIGNAL */  // leaves have no index bits (IW = 0 -> 1-bit dummies)
  input  wire [IWP-1:0]      ia,
  input  wire [IWP-1:0]      ib,
  /* verilator lint_on UNUSEDSIGNAL */
  output wire [KW-1:0]       k,
  output wire [IW:0]         ix
);
  wire sel = kb < ka;
  assign k = sel ? kb : ka;
  generate
    if (IW == 0) begin : g_leaf
      assign ix = sel;
    end else begin : g_inner
      assign ix = sel ? {1'b1, ib[IW-1:0]} : {1'b0, ia[IW-1:0]};
    end
  endgenerate
endmodule
