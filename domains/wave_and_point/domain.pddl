; wave_and_point: a receptionist arm. It greets visitors with a wave, shows them the way by
; pointing at a landmark, asks the next visitor to wait with an open palm, and lowers the hand.
;
;   raise-hand   III  {Pw Ow // Os}     void                 hand up, upper arm out sideways
;   wave         I    void              {Os, S}              the forearm swings about r
;   point-at     VII  {Pw Ow // Os}     {Os, soft}           eq. 12's type: the shoulder turns
;                                                            about the vertical towards ?t
;   show-palm    VI   {Pw Ow // Os}     {Os theta_e, hard}   "please wait", palm to the visitor
;   lower-hand   IV   {Pw Ow}           {Os theta_e, hard}   back to rest about l, elbow still
;   describe-way      (purely symbolic: no annotation, no motion)
;
; Pointing at a landmark the arm cannot point at (no IK, joint limits) makes it (hidden ?t);
; point-at needs (not (hidden ?t)) and describe-way, the spoken directions, needs
; (hidden ?t): the plan then tells the way instead of pointing.
;
; What the annotations assume of the scene. Frame: the arm's base frame, z up, x forward,
; y to the robot's left; metres and radians; a Pw goal is the wrist centre's target point.
;   position(?x)   the centre of object ?x (landmarks: a point on them)
;   shoulder       named pose: the shoulder centre (field .position)
;   wave_pose      named pose: the hand beside the head, palm forward (.position, .Ow)
;   rest           named pose: the arm's rest pose (.position, .Ow)
;   arm_reach      number [m]: upper arm plus forearm length
; Visitors are symbolic only; landmarks are scene objects named as in the problems.

(define (domain wave_and_point)
  (:requirements :strips :typing :negative-preconditions)
  (:types person landmark - object)
  (:predicates
    (hand-down)
    (hand-raised)
    (greeted ?p - person)
    (shown ?p - person ?t - landmark)
    (asked-to-wait ?p - person)
    (hidden ?t - landmark))

  (:action raise-hand
    :parameters ()
    ;; @gc {Pw Ow^g(Pw=wave_pose.position, Ow=wave_pose.Ow)
    ;;      // Os^g(r=[0, -1, 0], l=[1, 0, 0])}
    :precondition (not (hand-raised))
    :effect (and (hand-raised) (not (hand-down))))

  ; the upper arm turns 20 deg about its own axis r, the elbow and the hand held: the raised
  ; forearm swings; two waves in a row still leave COMAN's shoulder room to point
  (:action wave
    :parameters (?p - person)
    ;; @pc {Os theta_e Ow^p(Os=(rotation, axis=r, S=-20deg), theta_e=void, Ow=void)}
    :precondition (hand-raised)
    :effect (greeted ?p))

  ; the wrist at 0.8 of the arm's reach towards ?t (horizontally), fingers towards it, palm
  ; down; below that priority, the upper arm horizontal towards ?t (r), l up
  (:action point-at
    :parameters (?p - person ?t - landmark)
    ;; @gc {Pw Ow^g(
    ;;        Pw=shoulder.position + 0.8 * arm_reach * unit([position(?t).x - shoulder.position.x,
    ;;                                                  position(?t).y - shoulder.position.y, 0]),
    ;;        Ow=(f=unit([position(?t).x - shoulder.position.x,
    ;;                    position(?t).y - shoulder.position.y, 0]), p=[0, 0, -1]))
    ;;      // Os^g(r=unit([position(?t).x - shoulder.position.x,
    ;;                      position(?t).y - shoulder.position.y, 0]), l=[0, 0, 1])}
    ;; @pc {Os^p(rotation, axis=-z_b), soft}
    ;; @on-failure unreachable => (hidden ?t)
    ;; @on-failure limits => (hidden ?t)
    ;; @on-failure collision => (hidden ?t)
    :precondition (and (greeted ?p) (hand-raised) (not (hidden ?t)))
    :effect (and (shown ?p ?t) (not (hand-raised))))

  ; the hand ahead of the shoulder, fingers up, the palm towards the visitor in front of the
  ; robot: turned 10 deg from straight ahead towards the body's midline (a palm straight
  ; ahead needs the forearm pronated 90 deg, past the human arm's 80 deg at every swivel)
  (:action show-palm
    :parameters (?p - person)
    ;; @gc {Pw Ow^g(Pw=shoulder.position + 0.7 * arm_reach * [1, 0, 0],
    ;;              Ow=(f=[0, 0, 1], p=unit([1, 0.176, 0])))
    ;;      // Os^g(r=unit([1, 0, -1]), l=[0, 1, 0])}
    ;; @pc {Os theta_e^p(Os=(rotation, axis=r), theta_e=void), hard}
    :precondition (and (greeted ?p) (not (hand-down)))
    :effect (and (asked-to-wait ?p) (not (hand-raised))))

  (:action lower-hand
    :parameters ()
    ;; @gc {Pw Ow^g(Pw=rest.position, Ow=rest.Ow)}
    ;; @pc {Os theta_e^p(Os=(rotation, axis=l), theta_e=void), hard}
    :precondition (not (hand-down))
    :effect (and (hand-down) (not (hand-raised))))

  (:action describe-way
    :parameters (?p - person ?t - landmark)
    :precondition (and (greeted ?p) (hidden ?t))
    :effect (shown ?p ?t))
)
