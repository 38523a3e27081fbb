; auvplan obligation total_width_nonnegative/survey
; claim: action 'survey' preserves invariant 'total_width_nonnegative' (under the assumptions and all invariants)
; the script asserts the negation: unsat = proven, sat = refuted
; 
(set-info :status unknown)
(declare-sort area 0)
 (declare-sort waypoint 0)
 (declare-fun survey_speed () Real)
(declare-fun sonar_range () Real)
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
(declare-fun auv_at (waypoint) Bool)
(declare-fun can_transit () Bool)
(declare-fun can_survey () Bool)
(declare-fun total_time () Real)
(declare-fun total_uncertainty () Real)
(declare-fun total_data () Real)
(declare-fun total_width () Real)
(declare-fun is_survey (waypoint waypoint) Bool)
(declare-fun arg.to () waypoint)
(declare-fun arg.from () waypoint)
(assert
 (> survey_speed 0.0))
(assert
 (> sonar_range 0.0))
(assert
 (>= leg_length 0.0))
(assert
 (>= survey_data 0.0))
(assert
 (> data_threshold 0.0))
(assert
 (>= uncertainty_survey 0.0))
(assert
 (forall ((var.v area) )(let ((?x48 (bit_rate var.v)))
 (> ?x48 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x57 (time_transit var.w1 var.w2)))
 (>= ?x57 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x60 (time_gps var.w1 var.w2)))
 (>= ?x60 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x65 (time_revisit var.w1 var.w2 var.v)))
 (>= ?x65 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x68 (time_comm var.w1 var.w2 var.v)))
 (>= ?x68 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x63 (uncertainty_transit var.w1 var.w2)))
 (>= ?x63 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x73 (uncertainty_gps var.w1 var.w2)))
 (>= ?x73 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x77 (uncertainty_revisit var.w1 var.w2 var.v)))
 (>= ?x77 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x80 (uncertainty_comm var.w1 var.w2 var.v)))
 (>= ?x80 0.0)))
 )
(assert
 (exists ((var.w waypoint) )(auv_at var.w))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let (($x87 (= var.w1 var.w2)))
 (=> (and (auv_at var.w1) (auv_at var.w2)) $x87)))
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
 (>= total_width 0.0))
(assert
 (let (($x112 (is_survey arg.from arg.to)))
 (let (($x111 (auv_at arg.from)))
 (and $x111 can_survey $x112 (> sonar_range total_uncertainty) (< (+ total_data survey_data) data_threshold)))))
(assert
 (and (distinct survey_speed 0.0) true))
(assert
 (let (($x164 (>= (+ total_width sonar_range (* (- 1.0) total_uncertainty)) 0.0)))
 (not $x164)))
(check-sat)
