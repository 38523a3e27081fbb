; auvplan obligation total_uncertainty_nonnegative/transit_comm
; claim: action 'transit_comm' preserves invariant 'total_uncertainty_nonnegative' (under the assumptions and all invariants)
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
(declare-fun comm_radius (area) Real)
(declare-fun arg.via () area)
(declare-fun is_comm (waypoint waypoint area) Bool)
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
 (forall ((var.v area) )(let ((?x49 (bit_rate var.v)))
 (> ?x49 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x58 (time_transit var.w1 var.w2)))
 (>= ?x58 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x61 (time_gps var.w1 var.w2)))
 (>= ?x61 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x66 (time_revisit var.w1 var.w2 var.v)))
 (>= ?x66 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x69 (time_comm var.w1 var.w2 var.v)))
 (>= ?x69 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x64 (uncertainty_transit var.w1 var.w2)))
 (>= ?x64 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x74 (uncertainty_gps var.w1 var.w2)))
 (>= ?x74 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x78 (uncertainty_revisit var.w1 var.w2 var.v)))
 (>= ?x78 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x81 (uncertainty_comm var.w1 var.w2 var.v)))
 (>= ?x81 0.0)))
 )
(assert
 (exists ((var.w waypoint) )(auv_at var.w))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let (($x88 (= var.w1 var.w2)))
 (=> (and (auv_at var.w1) (auv_at var.w2)) $x88)))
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
 (let (($x113 (is_comm arg.from arg.to arg.via)))
 (let (($x112 (auv_at arg.from)))
 (and $x112 can_transit $x113 (< total_uncertainty (comm_radius arg.via))))))
(assert
 (let ((?x124 (bit_rate arg.via)))
 (and (distinct ?x124 0.0) true)))
(assert
 (let (($x167 (>= (+ total_uncertainty (uncertainty_comm arg.from arg.to arg.via)) 0.0)))
 (not $x167)))
(check-sat)
