// The per-period datapath of the core, bit-exact to the fast path of
// hls/atmd_core.hpp: per channel lowpass -> integrator -> integrator, the
// feedback law, the control window and the output stage. The coefficient set
// (low-pass, integrator, gains) and the frequency it was computed for come
// from the coefficient engine, swapped whole at a period boundary; in this
// version they are ports (the engine is the next block to land).
//
//   a1_i, a2_i (24 b) -> atmd_lowpass (Q4.44) -> atmd_integrator (Q10.46 v')
//                     -> atmd_integrator (Q10.46 x') -> atmd_feedback_law (Q8.40)
//   fe_meas_i (measured), fe_valid_i -> atmd_control_window -> on
//   admit_fe_i -> atmd_control_window -> admit_o (combinational, for the swap)
//   force, on -> atmd_output_stage -> dac_o (16 b)
// Combinational from the strobe's inputs to dac_o; state advances on strobe_i.
`default_nettype none

module atmd_fast_path (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               strobe_i,
  // ADC codes
  input  logic signed [23:0] a1_i,
  input  logic signed [23:0] a2_i,
  // Coefficient set in force
  input  logic signed [39:0] b0_i,
  input  logic signed [39:0] a1c_i,
  input  logic signed [39:0] a2c_i,
  input  logic signed [47:0] pole_i,
  input  logic signed [47:0] gain_i,
  input  logic signed [47:0] gp_i,
  input  logic signed [47:0] gv_i,
  input  logic signed [39:0] fe_meas_i,
  input  logic               feasible_i,
  // Measurement and configuration
  input  logic               fe_valid_i,
  input  logic               relative_i,
  input  logic               position_i,
  input  logic signed [39:0] window_lo_i,
  input  logic signed [39:0] window_hi_i,
  input  logic signed [39:0] window_edge_tol_i,
  input  logic signed [39:0] window_hysteresis_i,
  input  logic signed [47:0] limit_i,
  input  logic        [31:0] ramp_step_i,
  // Outputs and trace
  output logic signed [15:0] dac_o,
  output logic               limited_o,
  output logic               dac_saturated_o,
  output logic               window_on_o,
  input  logic signed [39:0] admit_fe_i,  // a new set's frequency
  output logic               admit_o,     // inside the stays-on window
  output logic        [31:0] ramp_o,
  output logic signed [47:0] force_o,
  output logic signed [47:0] command_o,
  output logic signed [47:0] a_tab_o,
  output logic signed [55:0] v_tab_o,
  output logic signed [55:0] x_tab_o,
  output logic signed [47:0] a_abs_o,
  output logic signed [55:0] v_abs_o,
  output logic signed [55:0] x_abs_o
);

  atmd_lowpass u_lowpass_tab (
    .clk_i, .rst_ni, .strobe_i, .x_i(a1_i), .b0_i, .a1_i(a1c_i), .a2_i(a2c_i), .y_o(a_tab_o)
  );
  atmd_lowpass u_lowpass_abs (
    .clk_i, .rst_ni, .strobe_i, .x_i(a2_i), .b0_i, .a1_i(a1c_i), .a2_i(a2c_i), .y_o(a_abs_o)
  );

  atmd_integrator #(.IN_W(48), .IN_F(44)) u_velocity_tab (
    .clk_i, .rst_ni, .strobe_i, .x_i(a_tab_o), .pole_i, .gain_i, .y_o(v_tab_o)
  );
  atmd_integrator #(.IN_W(56), .IN_F(46)) u_position_tab (
    .clk_i, .rst_ni, .strobe_i, .x_i(v_tab_o), .pole_i, .gain_i, .y_o(x_tab_o)
  );
  atmd_integrator #(.IN_W(48), .IN_F(44)) u_velocity_abs (
    .clk_i, .rst_ni, .strobe_i, .x_i(a_abs_o), .pole_i, .gain_i, .y_o(v_abs_o)
  );
  atmd_integrator #(.IN_W(56), .IN_F(46)) u_position_abs (
    .clk_i, .rst_ni, .strobe_i, .x_i(v_abs_o), .pole_i, .gain_i, .y_o(x_abs_o)
  );

  atmd_feedback_law u_feedback_law (
    .relative_i, .position_i, .gp_i, .gv_i,
    .a_tab_i(a_tab_o), .v_tab_i(v_tab_o), .x_tab_i(x_tab_o),
    .a_abs_i(a_abs_o), .v_abs_i(v_abs_o), .x_abs_i(x_abs_o),
    .force_o
  );

  atmd_control_window u_control_window (
    .clk_i, .rst_ni, .strobe_i, .fe_i(fe_meas_i), .valid_i(fe_valid_i), .feasible_i,
    .lo_i(window_lo_i), .hi_i(window_hi_i), .edge_tol_i(window_edge_tol_i),
    .hysteresis_i(window_hysteresis_i), .admit_fe_i, .on_o(window_on_o), .admit_o
  );

  atmd_output_stage u_output_stage (
    .clk_i, .rst_ni, .strobe_i, .force_i(force_o), .on_i(window_on_o), .limit_i, .ramp_step_i,
    .command_o, .ramp_o, .dac_o, .limited_o, .dac_saturated_o
  );

endmodule

`default_nettype wire
