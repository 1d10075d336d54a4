// Primary line buffer of one image: keeps the WIN-1 previous image lines and delivers, one step
// after a pixel enters, the registered image column under it: col[8*i +: 8] is row y-(WIN-1)+i,
// so col[8*(WIN-1) +: 8] is the pixel that entered.
//
// LINEBUF = "REG": WIN-1 register shift chains of MAX_WIDTH pixels (thesis Fig. 4.3); the chain
//                  is tapped at the run-time width W, the tap feeds the next line's chain.
// LINEBUF = "MEM": one dual-port memory of (WIN-1)*MAX_WIDTH pixels (thesis Figs. 3.14, 4.4):
//                  one write pointer wp and WIN-1 read pointers rp[k] = wp - k*W, each a counter
//                  that wraps at (WIN-1)*W. rp[WIN-1] equals wp (read-before-write: the oldest
//                  line is read in the same cycle it is overwritten). Synchronous reads.
module pu_linebuf #(
  parameter WIN       = 3,
  parameter MAX_WIDTH = 1024,
  parameter LINEBUF   = "MEM",
  parameter XW        = $clog2(MAX_WIDTH + 1)
) (
  input  wire              clk,
  input  wire              init,   // frame start: (re)load the pointers / tap for width
  input  wire [XW-1:0]     width,  // sampled when init is high
  input  wire              en,     // one pixel step
  input  wire [7:0]        px,
  output wire [8*WIN-1:0]  col
);
  genvar k;
  generate
    if (LINEBUF == "REG") begin : g_reg
      localparam OW = $clog2(8 * MAX_WIDTH);
      reg  [OW-1:0]            tap_off;        // 8*(W-1): bit offset of the pixel W steps old
      reg  [8*WIN-1:0]         col_q;
      wire [8*(WIN-1)-1:0]     taps;           // taps[8*(k-1) +: 8]: pixel k lines up
      /* verilator lint_off UNUSEDSIGNAL */  // W-1 < MAX_WIDTH: the top bit is always 0
      wire [XW-1:0]            wm1 = width - 1'b1;
      /* verilator lint_on UNUSEDSIGNAL */
      always @(posedge clk) if (init) tap_off <= {wm1[OW-4:0], 3'b000};
      for (k = 1; k < WIN; k = k + 1) begin : g_line
        reg  [8*MAX_WIDTH-1:0] chain;          // chain[8*j +: 8]: pixel j+1 steps old
        wire [7:0]             chain_in;
        if (k == 1) begin : g_first
          assign chain_in = px;
        end else begin : g_next
          assign chain_in = taps[8*(k-2) +: 8];
        end
        always @(posedge clk) if (en) chain <= {chain[8*MAX_WIDTH-9:0], chain_in};
        assign taps[8*(k-1) +: 8] = chain[tap_off +: 8];
      end
      always @(posedge clk) if (en) col_q <= {px, reverse_lines(taps)};
      assign col = col_q;
    end else begin : g_mem
      localparam DEPTH = (WIN - 1) * MAX_WIDTH;
      localparam AW    = $clog2(DEPTH);
      reg [7:0]    mem [0:DEPTH-1];
      reg [AW-1:0] wp;
      reg [AW-1:0] last;                       // (WIN-1)*W - 1
      reg [7:0]    px_q;
      /* verilator lint_off UNUSEDSIGNAL */  // products < DEPTH: only AW bits matter
      wire [31:0]  lb_words = (WIN - 1) * {{(32-XW){1'b0}}, width};
      wire [31:0]  lb_last  = lb_words - 1;
      /* verilator lint_on UNUSEDSIGNAL */
      always @(posedge clk) begin
        if (init) begin
          wp   <= {AW{1'b0}};
          last <= lb_last[AW-1:0];
        end else if (en) begin
          wp <= (wp == last) ? {AW{1'b0}} : wp + 1'b1;
        end
        if (en) begin
          mem[wp] <= px;
          px_q    <= px;
        end
      end
      assign col[8*(WIN-1) +: 8] = px_q;
      for (k = 1; k < WIN; k = k + 1) begin : g_rd
        reg [AW-1:0] rp;                       // k lines behind wp
        reg [7:0]    rd;
        /* verilator lint_off UNUSEDSIGNAL */
        wire [31:0]  rp0 = (WIN - 1 - k) * {{(32-XW){1'b0}}, width};
        /* verilator lint_on UNUSEDSIGNAL */
        always @(posedge clk) begin
          if (init) rp <= rp0[AW-1:0];
          else if (en) rp <= (rp == last) ? {AW{1'b0}} : rp + 1'b1;
          if (en) rd <= mem[rp];
        end
        assign col[8*(WIN-1-k) +: 8] = rd;
      end
    end
  endgenerate

  // {line WIN-1 up, ..., line 1 up} from taps ordered {line WIN-1, ..., line 1} -> rows 0..WIN-2.
  function [8*(WIN-1)-1:0] reverse_lines(input [8*(WIN-1)-1:0] t);
    integer i;
    begin
      for (i = 0; i < WIN - 1; i = i + 1) reverse_lines[8*i +: 8] = t[8*(WIN-2-i) +: 8];
    end
  endfunction
endmodule
