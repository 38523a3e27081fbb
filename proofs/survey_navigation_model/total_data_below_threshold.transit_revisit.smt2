; auvplan obligation total_data_below_threshold/transit_revisit
; claim: action 'transit_revisit' preserves invariant 'total_data_below_threshold' (under the assumptions and all invariants)
; the script asserts the negation: unsat = proven, sat = refuted
; 
(set-info :status unknown)
(declare-sort area 0)
 (declare-sort waypoint 0)
 (declare-fun survey_speed () Real)
(declare-fun sonar_range () Real)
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
(declare-fun auv_at (waypoint) Bool)
(declare-fun can_transit () Bool)
(declare-fun can_survey () Bool)
(declare-fun total_time () Real)
(declare-fun total_uncertainty () Real)
(declare-fun total_data () Real)
(declare-fun total_width () Real)
(declare-fun max_uncertainty () Real)
(declare-fun arg.via () area)
(declare-fun arg.to () waypoint)
(declare-fun arg.from () waypoint)
(declare-fun area_width () Real)
(declare-fun uncertainty_survey_from (waypoint) Real)
(declare-fun has_survey (waypoint) Bool)
(declare-fun is_revisit (waypoint waypoint area) Bool)
(assert
 (> survey_speed 0.0))
(assert
 (> sonar_range 0.0))
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x41 (leg_length var.w1 var.w2)))
 (>= ?x41 0.0)))
 )
(assert
 (>= survey_data 0.0))
(assert
 (> data_threshold 0.0))
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x50 (uncertainty_survey var.w1 var.w2)))
 (>= ?x50 0.0)))
 )
(assert
 (forall ((var.v area) )(let ((?x53 (bit_rate var.v)))
 (> ?x53 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x60 (time_transit var.w1 var.w2)))
 (>= ?x60 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x63 (time_gps var.w1 var.w2)))
 (>= ?x63 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x68 (time_revisit var.w1 var.w2 var.v)))
 (>= ?x68 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x71 (time_comm var.w1 var.w2 var.v)))
 (>= ?x71 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x66 (uncertainty_transit var.w1 var.w2)))
 (>= ?x66 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let ((?x76 (uncertainty_gps var.w1 var.w2)))
 (>= ?x76 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x80 (uncertainty_revisit var.w1 var.w2 var.v)))
 (>= ?x80 0.0)))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) (var.v area) )(let ((?x83 (uncertainty_comm var.w1 var.w2 var.v)))
 (>= ?x83 0.0)))
 )
(assert
 (exists ((var.w waypoint) )(auv_at var.w))
 )
(assert
 (forall ((var.w1 waypoint) (var.w2 waypoint) )(let (($x90 (= var.w1 var.w2)))
 (=> (and (auv_at var.w1) (auv_at var.w2)) $x90)))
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
 (<= total_uncertainty max_uncertainty))
(assert
 (let ((?x123 (uncertainty_survey_from arg.to)))
 (let ((?x122 (uncertainty_revisit arg.from arg.to arg.via)))
 (let (($x121 (has_survey arg.to)))
 (let (($x128 (and $x121 (< (+ ?x122 ?x123) sonar_range) (< (+ total_data survey_data) data_threshold))))
 (let (($x133 (or $x128 (and (>= total_width area_width) (<= total_data 0.0)))))
 (let (($x120 (is_revisit arg.from arg.to arg.via)))
 (let (($x119 (auv_at arg.from)))
 (and $x119 can_transit $x120 $x133 (<= ?x122 max_uncertainty))))))))))
(assert
 (let (($x104 (< total_data data_threshold)))
 (not $x104)))
(check-sat)
