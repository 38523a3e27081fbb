; auvplan obligation auv_at_some_waypoint/transit_comm
; claim: action 'transit_comm' preserves invariant 'auv_at_some_waypoint' (under the assumptions and all invariants)
; the script asserts the negation: unsat = proven, sat = refuted
; 
(set-info :status unknown)
(declare-sort area 0)
 (declare-sort waypoint 0)
 (declare-fun survey_speed () Real)
(declare-fun leg_length (waypoint waypoint) Real)
(declare-fun survey_data () Real)
(declare-fun data_threshold () Real)
(declare-fun uncertainty_survey (waypoint waypoint) Real)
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
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x37 (leg_length var.w1 var.w2)))
 (>= ?x37 0.0)))
 )
(assert
 (>= survey_data 0.0))
(assert
 (> data_threshold 0.0))
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x46 (uncertainty_survey var.w1 var.w2)))
 (>= ?x46 0.0)))
 )
(assert
 (forall ((var.v area) )(let ((?x49 (bit_rate var.v)))
 (> ?x49 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x56 (time_transit var.w1 var.w2)))
 (>= ?x56 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x59 (time_gps var.w1 var.w2)))
 (>= ?x59 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x64 (time_revisit var.w1 var.w2 var.v)))
 (>= ?x64 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x67 (time_comm var.w1 var.w2 var.v)))
 (>= ?x67 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x62 (uncertainty_transit var.w1 var.w2)))
 (>= ?x62 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x72 (uncertainty_gps var.w1 var.w2)))
 (>= ?x72 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x76 (uncertainty_revisit var.w1 var.w2 var.v)))
 (>= ?x76 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x79 (uncertainty_comm var.w1 var.w2 var.v)))
 (>= ?x79 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x75 (time_fix_mid var.w1 var.w2)))
 (>= ?x75 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x84 (uncertainty_fix_mid var.w1 var.w2)))
 (>= ?x84 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x87 (lane_slope_gps var.w1 var.w2)))
 (>= ?x87 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x91 (lane_slope_revisit var.w1 var.w2 var.v)))
 (>= ?x91 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x90 (lane_slope_fix_mid var.w1 var.w2)))
 (>= ?x90 0.0)))
 )
(assert
 (exists ((var.w waypoint) )(auv_at var.w))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let (($x101 (= var.w1 var.w2)))
 (=> (and (auv_at var.w1) (auv_at var.w2)) $x101)))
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
 (let (($x153 (<= (+ total_uncertainty (uncertainty_comm arg.from arg.to arg.via)) max_uncertainty)))
 (let (($x150 (or (and (has_survey arg.to) (< survey_data data_threshold)) and)))
 (let (($x145 (is_comm arg.from arg.to arg.via)))
 (let (($x144 (auv_at arg.from)))
 (and $x144 can_transit $x145 $x150 $x153))))))
(assert
 (let ((?x164 (bit_rate arg.via)))
 (and (distinct ?x164 0.0) true)))
(assert
 (let (($x230 (exists ((var.w waypoint) )(or (= arg.to var.w) (and (not (= arg.from var.w)) (auv_at var.w))))
 ))
 (not $x230)))
(check-sat)
