// Primary line buffer of one image: keeps the WIN-1 previous image lines and delivers, one step
// after a pixel enters, the registered image column under it: col[8*i +: 8] is row y-(WIN-1)+i,
// so col[8*(WIN-1) +: 8] is the pixel that entered.
//
// LINEBUF = "REG": WIN-1 register shift chains of MAX_WIDTH pixels (thesis Fig. 4.3), shifted a
//                  32-bit input word (4 pixels) at a time; each chain is tapped one run-time line
//                  (ceil(W/4) words) back and the tap feeds the next line's chain.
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
  input  wire [7:0]        px,     // the pixel entering (0 once the frame's input is read)
  /* verilator lint_off UNUSEDSIGNAL */  // word/push/bsel are used by "REG" only
  input  wire [31:0]       word,   // the input word holding px
  input  wire              push,   // en on the word's last pixel (the word is read)
  input  wire [1:0]        bsel,   // byte of px in its word (x mod 4)
  /* verilator lint_on UNUSEDSIGNAL */
  output wire [8*WIN-1:0]  col
);
  genvar k;
  generate
    if (LINEBUF == "REG") begin : g_reg
      // Word-wide shift chains: a line is ceil(W/4) words (lines start on word boundaries), so
      // the word holding pixel x one line up is always at chain position ceil(W/4)-1 while the
      // current line's word for x is being read. The chains shift once per input word.
      localparam NWD = (MAX_WIDTH + 3) / 4;
      localparam OW  = $clog2(32 * NWD);
      reg  [OW-1:0]            tap_off;        // 32*(ceil(W/4)-1): bit offset of the word W/4 back
      reg  [8*WIN-1:0]         col_q;
      wire [32*(WIN-1)-1:0]    taps;           // taps[32*(k-1) +: 32]: word k lines up
      /* verilator lint_off UNUSEDSIGNAL */
      wire [XW-1:0]            wpl_m1 = ((width + {{(XW-2){1'b0}}, 2'd3}) >> 2) - 1'b1;
      /* verilator lint_on UNUSEDSIGNAL */
      always @(posedge clk) if (init) tap_off <= {wpl_m1[OW-6:0], 5'b00000};
      // All WIN-1 chains in one vector (line k at [32*NWD*(k-1) +: 32*NWD]), shifted together by
      // one always block: line 1 takes the input word, line k > 1 the tap of line k-1.
      reg  [32*NWD*(WIN-1)-1:0] chains;        // word j of line k: j+1 pushes old
      wire [32*(WIN-1)-1:0]     chain_in = {taps[32*(WIN-2)-1:0], word};   // WIN >= 3
      integer n;
      always @(posedge clk) if (push) begin
        for (n = 0; n < WIN - 1; n = n + 1)
          chains[32*NWD*n +: 32*NWD] <= {chains[32*NWD*n +: 32*(NWD-1)], chain_in[32*n +: 32]};
      end
      for (k = 1; k < WIN; k = k + 1) begin : g_line
        wire [32*NWD-1:0] line = chains[32*NWD*(k-1) +: 32*NWD];
        assign taps[32*(k-1) +: 32] = line[tap_off +: 32];
      end
      always @(posedge clk) if (en) col_q <= {px, pick(taps, bsel)};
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

  // Byte bsel of every tap word, ordered as column rows 0..WIN-2 (tap k -> row WIN-1-k).
  function [8*(WIN-1)-1:0] pick(input [32*(WIN-1)-1:0] t, input [1:0] b);
    integer i;
    begin
      for (i = 0; i < WIN - 1; i = i + 1) pick[8*i +: 8] = t[32*(WIN-2-i) + 8*b +: 8];
    end
  endfunction
endmodule
