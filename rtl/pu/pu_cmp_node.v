// Binary comparator tree over DMAX candidate keys (log2 DMAX levels, combinational).
// Each node keeps the smaller key; on equal keys the left child, i.e. the smaller d, wins.
// With key = {invalid, SAD, WIN*WIN - SIM} this is exactly the spec's tie rule:
// smallest SAD, then largest SIM, then smallest d.
module pu_cmp_tree #(
  parameter DMAX = 32,
  parameter KW   = 17,
  parameter IW   = $clog2(DMAX)
) (
  input  wire [KW*DMAX-1:0] keys,   // candidate d at [KW*d +: KW]
  output wire [IW-1:0]      best
);
  genvar l, p;
  generate
    for (l = 0; l < IW; l = l + 1) begin : g_lv
      localparam NN = DMAX >> (l + 1);
      /* verilator lint_off UNUSEDSIGNAL */  // the root's key is not needed
      wire [KW*NN-1:0]     k;
      /* verilator lint_on UNUSEDSIGNAL */
      wire [(l+1)*NN-1:0]  ix;              // index within the node's subtree: l+1 bits
      for (p = 0; p < NN; p = p + 1) begin : g_nd
        wire [KW-1:0] ka, kb;
        wire [l:0]    ia, ib;
        if (l == 0) begin : g_leaf
          assign ka = keys[KW*(2*p) +: KW];
          assign kb = keys[KW*(2*p+1) +: KW];
          assign ia = 1'b0;
          assign ib = 1'b1;
        end else begin : g_inner
          assign ka = g_lv[l-1].k[KW*(2*p) +: KW];
          assign kb = g_lv[l-1].k[KW*(2*p+1) +: KW];
          assign ia = {1'b0, g_lv[l-1].ix[l*(2*p) +: l]};
          assign ib = {1'b1, g_lv[l-1].ix[l*(2*p+1) +: l]};
        end
        wire sel = kb < ka;
        assign k[KW*p +: KW]     = sel ? kb : ka;
        assign ix[(l+1)*p +: l+1] = sel ? ib : ia;
      end
    end
  endgenerate
  assign best = g_lv[IW-1].ix[IW-1:0];
endmodule
