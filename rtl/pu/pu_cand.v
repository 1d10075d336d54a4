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

  wire [8*NW-1:0] dif;
  wire [NW-1:0]   lt;

  genvar i, j;
  generate
    for (j = 0; j < WIN; j = j + 1) begin : g_col
      if (REUSE == 0 || j == WIN - 1) begin : g_sub
        for (i = 0; i < WIN; i = i + 1) begin : g_px
          wire [7:0] a  = lw[8*(WIN*j+i) +: 8];
          wire [7:0] b  = rw[8*(WIN*j+i) +: 8];
          wire [7:0] dd = (a > b) ? a - b : b - a;
          assign dif[8*(WIN*j+i) +: 8] = dd;
          assign lt[WIN*j+i]           = dd < t;
        end
      end else begin : g_reuse
        reg [8*WIN-1:0] dq;
        reg [WIN-1:0]   lq;
        always @(posedge clk) if (en) begin
          dq <= dif[8*WIN*(j+1) +: 8*WIN];
          lq <= lt[WIN*(j+1) +: WIN];
        end
        assign dif[8*WIN*j +: 8*WIN] = dq;
        assign lt[WIN*j +: WIN]      = lq;
      end
    end
  endgenerate

  // SAD adder tree (column sums, then across the columns) and the similarity counter.
  reg [SADW-1:0] sad;
  reg [SADW-1:0] csum;
  reg [SIMW-1:0] sim;
  integer c, r;
  always @* begin
    sad = {SADW{1'b0}};
    for (c = 0; c < WIN; c = c + 1) begin
      csum = {SADW{1'b0}};
      for (r = 0; r < WIN; r = r + 1) csum = csum + {{(SADW-8){1'b0}}, dif[8*(WIN*c+r) +: 8]};
      sad = sad + csum;
    end
    sim = $countones(lt);
  end

  always @(posedge clk) if (en) key <= {xn < XMIN, sad, NWS - sim};
endmodule
