// One disparity candidate d = D_IDX: absolute differences over the WIN x WIN window, the SAD adder
// tree and the similarity counter (diff < T), registered as one comparison key per step:
//   key = {invalid, SAD, WIN*WIN - SIM}
// so that the smallest key is the smallest SAD, then the largest SIM; invalid candidates
// (d > x - r, the right window would leave the image) carry the top bit and never win.
//
// REUSE = 0: WIN*WIN subtractors (thesis Fig. 4.10).
// REUSE = 1: only the newest window column is subtracted; the older columns are the previous
//            steps' differences (and their diff < T flags) shifted along registers, thesis
//            eq. 3.14 (D10 <= D20; D00 <= D10) and Fig. 4.11.
//
// Window layout (both images): column j (0 = oldest, WIN-1 = newest) at [8*WIN*j +: 8*WIN],
// row i (0 = top) inside it at [8*i +: 8].
module pu_cand #(
  parameter WIN   = 3,
  parameter D_IDX = 0,
  parameter REUSE = 0,
  parameter XW    = 11,
  parameter SADW  = $clog2(WIN * WIN * 255 + 1),
  parameter SIMW  = $clog2(WIN * WIN + 1),
  parameter KW    = 1 + SADW + SIMW
) (
  input  wire                 clk,
  input  wire                 en,
  /* verilator lint_off UNUSEDSIGNAL */  // REUSE = 1 reads only the newest columns
  input  wire [8*WIN*WIN-1:0] lw,
  input  wire [8*WIN*WIN-1:0] rw,
  /* verilator lint_on UNUSEDSIGNAL */
  input  wire [7:0]           t,
  input  wire [XW-1:0]        xn,    // image column of the newest window column
  output reg  [KW-1:0]        key
);
  localparam NW = WIN * WIN;
  localparam R  = (WIN - 1) / 2;
  // Valid while d <= xc - r with xc = xn - r the window centre.
  localparam [XW-1:0] XMIN = D_IDX + 2 * R;
  localparam [SIMW-1:0] NWS = NW;

  // One generate block per window pixel (row i of column j) keeps every difference a separate
  // 8-bit signal: cheap for Verilator, and the SAD adder tree is explicit: a chain down each
  // column, then across the column sums.
  genvar i, j;
  generate
    for (j = 0; j < WIN; j = j + 1) begin : g_col
      for (i = 0; i < WIN; i = i + 1) begin : g_px
        wire [7:0]      dd;   // |L - R|
        wire            lt;   // dd < T
        wire [SADW-1:0] ps;   // column partial sums (rows 0..i)
        wire [SIMW-1:0] pc;
        if (REUSE == 0 || j == WIN - 1) begin : g_sub
          wire [7:0] a = lw[8*(WIN*j+i) +: 8];
          wire [7:0] b = rw[8*(WIN*j+i) +: 8];
          assign dd = (a > b) ? a - b : b - a;
          assign lt = dd < t;
        end else begin : g_reuse
          // eq. 3.14: this column's difference is the next column's one, one step later.
          reg [7:0] dq;
          reg       lq;
          always @(posedge clk) if (en) begin
            dq <= g_col[j+1].g_px[i].dd;
            lq <= g_col[j+1].g_px[i].lt;
          end
          assign dd = dq;
          assign lt = lq;
        end
        if (i == 0) begin : g_top
          assign ps = {{(SADW-8){1'b0}}, dd};
          assign pc = {{(SIMW-1){1'b0}}, lt};
        end else begin : g_acc
          assign ps = g_col[j].g_px[i-1].ps + {{(SADW-8){1'b0}}, dd};
          assign pc = g_col[j].g_px[i-1].pc + {{(SIMW-1){1'b0}}, lt};
        end
      end
      wire [SADW-1:0] ts;     // window partial sums (columns 0..j)
      wire [SIMW-1:0] tc;
      if (j == 0) begin : g_first
        assign ts = g_px[WIN-1].ps;
        assign tc = g_px[WIN-1].pc;
      end else begin : g_next
        assign ts = g_col[j-1].ts + g_px[WIN-1].ps;
        assign tc = g_col[j-1].tc + g_px[WIN-1].pc;
      end
    end
  endgenerate

  wire [SADW-1:0] sad = g_col[WIN-1].ts;
  wire [SIMW-1:0] sim = g_col[WIN-1].tc;

  always @(posedge clk) if (en) key <= {xn < XMIN, sad, NWS - sim};
endmodule
