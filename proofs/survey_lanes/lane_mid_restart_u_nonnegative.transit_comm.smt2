; auvplan obligation lane_mid_restart_u_nonnegative/transit_comm
; claim: action 'transit_comm' preserves invariant 'lane_mid_restart_u_nonnegative' (under the assumptions and all invariants)
; the script asserts the negation: unsat = proven, sat = refuted
; 
(set-info :status unknown)
(declare-sort area 0)
 (declare-sort waypoint 0)
 (declare-fun survey_speed () Real)
(declare-fun leg_length () Real)
(declare-fun survey_data () Real)
(declare-fun data_threshold () Real)
(declare-fun uncertainty_survey () Real)
(declare-fun bit_rate (area) Real)
(declare-fun time_transit (waypoint waypoint) Real)
(declare-fun time_gps (waypoint waypoint) Real)
(declare-fun time_revisit (waypoint waypoint area) Real)
(declare-fun time_comm (waypoint waypoint area) Real)
(declare-fun uncertainty_transit (waypoint waypoint) Real)
(declare-fun uncertainty_gps (waypoint waypoint) Real)
(declare-fun uncertainty_revisit (waypoint waypoint area) Real)
(declare-fun uncertainty_comm (waypoint waypoint area) Real)
(declare-fun time_fix_mid (waypoint waypoint) Real)
(declare-fun uncertainty_fix_mid (waypoint waypoint) Real)
(declare-fun lane_slope_gps (waypoint waypoint) Real)
(declare-fun lane_slope_revisit (waypoint waypoint area) Real)
(declare-fun lane_slope_fix_mid (waypoint waypoint) Real)
(declare-fun auv_at (waypoint) Bool)
(declare-fun can_transit () Bool)
(declare-fun can_survey () Bool)
(declare-fun total_time () Real)
(declare-fun total_uncertainty () Real)
(declare-fun total_data () Real)
(declare-fun lane_start_u () Real)
(declare-fun lane_mid_u () Real)
(declare-fun lane_mid_restart_u () Real)
(declare-fun lane_end_u () Real)
(declare-fun lane_drift_start () Real)
(declare-fun lane_drift_mid () Real)
(declare-fun lane_drift_mid_restart () Real)
(declare-fun lane_drift_end () Real)
(declare-fun max_uncertainty () Real)
(declare-fun arg.via () area)
(declare-fun arg.to () waypoint)
(declare-fun arg.from () waypoint)
(declare-fun has_survey (waypoint) Bool)
(declare-fun is_comm (waypoint waypoint area) Bool)
(assert
 (> survey_speed 0.0))
(assert
 (>= leg_length 0.0))
(assert
 (>= survey_data 0.0))
(assert
 (> data_threshold 0.0))
(assert
 (>= uncertainty_survey 0.0))
(assert
 (forall ((var.v area) )(let ((?x45 (bit_rate var.v)))
 (> ?x45 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x54 (time_transit var.w1 var.w2)))
 (>= ?x54 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x57 (time_gps var.w1 var.w2)))
 (>= ?x57 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x62 (time_revisit var.w1 var.w2 var.v)))
 (>= ?x62 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x65 (time_comm var.w1 var.w2 var.v)))
 (>= ?x65 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x60 (uncertainty_transit var.w1 var.w2)))
 (>= ?x60 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x70 (uncertainty_gps var.w1 var.w2)))
 (>= ?x70 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x74 (uncertainty_revisit var.w1 var.w2 var.v)))
 (>= ?x74 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x77 (uncertainty_comm var.w1 var.w2 var.v)))
 (>= ?x77 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x73 (time_fix_mid var.w1 var.w2)))
 (>= ?x73 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x82 (uncertainty_fix_mid var.w1 var.w2)))
 (>= ?x82 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x85 (lane_slope_gps var.w1 var.w2)))
 (>= ?x85 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x89 (lane_slope_revisit var.w1 var.w2 var.v)))
 (>= ?x89 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x88 (lane_slope_fix_mid var.w1 var.w2)))
 (>= ?x88 0.0)))
 )
(assert
 (exists ((var.w waypoint) )(auv_at var.w))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let (($x99 (= var.w1 var.w2)))
 (=> (and (auv_at var.w1) (auv_at var.w2)) $x99)))
 )
(assert
 (or (and can_survey (not can_transit)) (and (not can_survey) can_transit)))
(assert
 (>= total_time 0.0))
(assert
 (>= total_uncertainty 0.0))
(assert
 (>= total_data 0.0))
(assert
 (< total_data data_threshold))
(assert
 (>= lane_start_u 0.0))
(assert
 (>= lane_mid_u 0.0))
(assert
 (>= lane_mid_restart_u 0.0))
(assert
 (>= lane_end_u 0.0))
(assert
 (>= lane_drift_start 0.0))
(assert
 (>= lane_drift_mid 0.0))
(assert
 (>= lane_drift_mid_restart 0.0))
(assert
 (>= lane_drift_end 0.0))
(assert
 (<= total_uncertainty max_uncertainty))
(assert
 (let (($x151 (<= (+ total_uncertainty (uncertainty_comm arg.from arg.to arg.via)) max_uncertainty)))
 (let (($x148 (or (and (has_survey arg.to) (< survey_data data_threshold)) and)))
 (let (($x143 (is_comm arg.from arg.to arg.via)))
 (let (($x142 (auv_at arg.from)))
 (and $x142 can_transit $x143 $x148 $x151))))))
(assert
 (let ((?x162 (bit_rate arg.via)))
 (and (distinct ?x162 0.0) true)))
(assert
 (let (($x126 (>= lane_mid_restart_u 0.0)))
 (not $x126)))
(check-sat)
