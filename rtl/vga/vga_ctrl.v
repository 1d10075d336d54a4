// VGA controller: 640x480 @ 60 Hz (800 x 525 pixel clocks; 25.175 MHz VESA, or whatever pixel
// clock the top gives it), reading its async FIFO one 32-bit word (4 pixels) at a time and
// driving the DE2-70's ADV7123 video DAC. Twin of models/vga (VgaTiming + VgaScanout; the
// equivalence is tests/rtl/vga_equiv_test.cpp).
//
// Timing (docs/vga.md): a frame starts with its first active pixel; a line is 640 active pixels,
// 16 front porch, 96 HSYNC (low), 48 back porch; a frame 480 active lines, 10 front porch,
// 2 VSYNC (low), 33 back porch. The first rising edge after rst_n is released starts pixel 0 of
// line RESET_LINE: with the default 480 the first frame starts after one vertical blanking
// (45 lines, 36,000 pixel clocks), as the platform's board starts its VGA model (start_edge);
// with 0 it starts at once. (h, v) is the position of the pixel the next edge starts; everything
// the DAC shows for that pixel is registered at that edge.
//
// FIFO read: word w of active line l is read at the edge that starts pixel 4w (rinc is high in
// the period before it), taking the first-word-fall-through head rdata; a read while rempty is
// high is refused by the FIFO (underflow): its 4 pixels show magenta and nothing is consumed, so
// later words show in later slots (the model's rule). Share rrst_n with this rst_n: rinc is high
// while both are in reset.
//
// Display: mode 0 = disparity, shown as saturate(round(d * 255 / (NUM_DISPARITIES - 1))) (round
// half to even, OpenCV's saturate_cast); 1 = left, 2 = right: the gray byte as is (which buffer
// the words come from is the memory controller's; frame_mode tells it). video_en low shows black
// (the scan-out still reads, underflows still show). mode and video_en are sampled at the first
// pixel of each frame and hold for the frame. DAC: 10 bits per colour, the 8-bit value in the
// MSBs and its 2 MSBs repeated below (255 -> 1023); 0 and VGA_BLANK_N low outside active video;
// VGA_SYNC_N low (no sync on green); VGA_CLK is the inverted pixel clock, so the DAC latches in
// the middle of each registered pixel.
`default_nettype none

module vga_ctrl #(
  parameter NUM_DISPARITIES = 64,  // D of the disparity scaling, 2..256
  parameter RESET_LINE      = 480  // line the scan starts in after reset (0..524)
) (
  input  wire        clk,          // pixel clock
  input  wire        rst_n,        // asynchronous, active low
  // read side of the async FIFO
  input  wire [31:0] rdata,
  input  wire        rempty,
  output wire        rinc,
  // display control, clk domain
  input  wire [1:0]  mode,         // 0 disparity, 1 left, 2 right (3 shows as left)
  input  wire        video_en,
  output reg  [1:0]  frame_mode,   // mode of the frame being scanned
  output reg         underflow,    // pulse: the read at the last edge was refused
  output reg         frame_done,   // pulse: the last read of a frame was at the last edge
  // ADV7123 DAC and sync pins
  output wire        vga_clk,
  output reg         vga_hs,
  output reg         vga_vs,
  output reg         vga_blank_n,
  output wire        vga_sync_n,
  output reg  [9:0]  vga_r,
  output reg  [9:0]  vga_g,
  output reg  [9:0]  vga_b
);
  localparam H_ACTIVE = 640, H_SYNC_BEGIN = 656, H_SYNC_END = 752, H_TOTAL = 800;
  localparam V_ACTIVE = 480, V_SYNC_BEGIN = 490, V_SYNC_END = 492, V_TOTAL = 525;

  // round(v * 255 / (D - 1)), half to even, saturated at 255.
  function [7:0] scale(input integer v);
    integer num, den, q;
    begin
      num = 510 * v + (NUM_DISPARITIES - 1);
      den = 2 * (NUM_DISPARITIES - 1);
      q = num / den;
      if (num % den == 0 && q % 2 == 1) q = q - 1;
      scale = q > 255 ? 8'd255 : q[7:0];
    end
  endfunction

  // The 256 scaled values as constants (elaboration-time calls): a ROM in logic.
  wire [8*256-1:0] disp_lut;
  genvar i;
  generate
    for (i = 0; i < 256; i = i + 1) begin : g_lut
      assign disp_lut[8*i +: 8] = scale(i);
    end
  endgenerate

  reg  [9:0]  h, v;                // the pixel the next edge starts
  reg  [31:0] word_q;              // the word being shown
  reg         lost_q;              // its read was refused
  reg         en_q;

  wire        active   = h < H_ACTIVE && v < V_ACTIVE;
  wire        read_now = active && h[1:0] == 2'b00;
  wire        first    = h == 10'd0 && v == 10'd0;
  wire [1:0]  mode_now = first ? mode : frame_mode;
  wire        en_now   = first ? video_en : en_q;
  wire        lost_now = read_now ? rempty : lost_q;
  wire [7:0]  byte_now = read_now ? rdata[7:0] : word_q[8*h[1:0] +: 8];
  wire [7:0]  value    = mode_now == 2'd0 ? disp_lut[8*byte_now +: 8] : byte_now;
  wire [9:0]  dac      = {value, value[7:6]};

  assign rinc       = read_now;
  assign vga_clk    = ~clk;
  assign vga_sync_n = 1'b0;

  always @(posedge clk or negedge rst_n) begin
    if (!rst_n) begin
      h           <= 10'd0;
      v           <= RESET_LINE[9:0];
      word_q      <= 32'd0;
      lost_q      <= 1'b0;
      en_q        <= 1'b0;
      frame_mode  <= 2'd0;
      underflow   <= 1'b0;
      frame_done  <= 1'b0;
      vga_hs      <= 1'b1;
      vga_vs      <= 1'b1;
      vga_blank_n <= 1'b0;
      vga_r       <= 10'd0;
      vga_g       <= 10'd0;
      vga_b       <= 10'd0;
    end else begin
      frame_mode <= mode_now;
      en_q       <= en_now;
      underflow  <= read_now & rempty;
      frame_done <= read_now && h == H_ACTIVE - 4 && v == V_ACTIVE - 1;
      if (read_now) begin
        lost_q <= rempty;
        if (!rempty) word_q <= rdata;
      end
      vga_hs      <= !(h >= H_SYNC_BEGIN && h < H_SYNC_END);
      vga_vs      <= !(v >= V_SYNC_BEGIN && v < V_SYNC_END);
      vga_blank_n <= active;
      if (!active) begin
        {vga_r, vga_g, vga_b} <= 30'd0;
      end else if (lost_now) begin                  // underflow: magenta
        {vga_r, vga_g, vga_b} <= {10'h3FF, 10'h000, 10'h3FF};
      end else if (!en_now) begin
        {vga_r, vga_g, vga_b} <= 30'd0;
      end else begin
        {vga_r, vga_g, vga_b} <= {dac, dac, dac};
      end
      if (h == H_TOTAL - 1) begin
        h <= 10'd0;
        v <= v == V_TOTAL - 1 ? 10'd0 : v + 1'b1;
      end else begin
        h <= h + 1'b1;
      end
    end
  end
endmodule

`default_nettype wire
