; push_box: the task of section 6.4 of Fang et al., "A2ML" (RAS 2019), fig. 13 (a).
;
; A table in front of the robot, a trash can on the ground under it, boxes A and B side by
; side on the table (B to the left of A, in the way of pushing A leftwards), something in the
; right hand at the start. Goal: box A pushed aside leftwards.
;
; The seven actions of the paper carry its goal and path constraints (sec. 6.4, listed
; below); approach, move and push take the box as a parameter:
;   A1 drop              III  {Pw Ow // Os}                     void
;   A2 retract           IV   {Pw Ow}                           {Os theta_e, hard}
;   A3 raise-hand        V    {Pw theta_sw}                     {Os, soft}
;   A4 approach-to-move  II   {Pw Ow theta_sw}                  void
;   A5 move-away         I    void                              {Os theta_e Ow}  (S given)
;   A6 approach-to-push  V    {Pw Ow}                           {Os theta_e Ow, soft}
;   A7 push              I    void                              {Pw Ow theta_sw, linear}
; plus withdraw (II): the hand back above the table from beside a box, so that a plan can go
; on from the state where a push failed.
;
; The planner is not told that B is in A's way: its first plan is drop, retract, raise-hand,
; approach-to-push A, push A. When the push collides with B, the failure rule of push adds
; (obstructs box-b box-a) and (path-blocked box-a); push needs (not (path-blocked ?b)), and
; only move-away clears it, so the next plan is the paper's A1-A7: B moved away first.
;
; What the annotations assume of the scene (the grounding's resolver). Frame: the arm's base
; frame, z up, x forward, y to the robot's left; metres and radians. Positions are points in
; that frame; a Pw goal is where the wrist centre must be (the grounding makes it relative
; to the shoulder centre).
;   position(?x)          the centre of object ?x
;   side(?x, [dx,dy,dz])  the centre of the face of ?x in that direction
;   trash_drop            named pose: the wrist between the table and the trash can, the
;                         palm towards the can (fields .position, .Ow, .f, .p)
;   beside_torso          named pose: the hand retracted on the right of the torso
;   above_table           named pose: the hand above the table (.position used)
;   hand.depth            number [m]: wrist centre to the palm's surface, along -p
;   hand.length           number [m]: wrist centre to the palm's centre, along f
; Objects are named as in the problem (box-a, box-b, thing).
; Hand orientation, pushing A and moving B alike: fingers forward (f = x), palm to the left
; (p = y), the palm 1 cm from the box's right face. B is moved by an elbow sweep from between
; the boxes: flexing the elbow by 25 deg (theta_e and O_w turning by -25 deg about l, the
; shoulder still) swings the palm leftwards and back towards the body, and B slides on the
; table out of A's way (and A's push). A pushed box slides on the table it stands on: it
; ends where the hand's horizontal motion leaves it (a2ml_tamp.tamp.world).

(define (domain push_box)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    movable - object
    box item - movable)
  (:predicates
    (holding ?t - item)
    (hand-empty)
    (in-trash ?t - item)
    (hand-over-trash)
    (hand-beside-torso)
    (hand-over-table)
    (ready-to-move ?b - box)
    (ready-to-push ?b - box)
    (moved-away ?b - box)
    (pushed-aside ?b - box)
    (obstructs ?o - movable ?b - box)
    (path-blocked ?b - box))

  ; A1: drop the thing in the hand over the trash can
  (:action drop
    :parameters (?t - item)
    ;; @gc {Pw Ow^g(Pw=trash_drop.position, Ow=trash_drop.Ow)
    ;;      // Os^g(r=[0, 0, -1], l=[0, 1, 0])}
    ;; @pc void
    ;; @removes ?t
    :precondition (holding ?t)
    :effect (and (not (holding ?t)) (hand-empty) (in-trash ?t) (hand-over-trash)
                 (not (hand-over-table)) (not (hand-beside-torso))))

  ; A2: retract the hand to the right of the torso, the shoulder turning about the vertical
  (:action retract
    :parameters ()
    ;; @gc {Pw Ow^g(Pw=beside_torso.position, Ow=beside_torso.Ow)}
    ;; @pc {Os theta_e^p(Os=(rotation, axis=z_b), theta_e=void), hard}
    :precondition (hand-over-trash)
    :effect (and (not (hand-over-trash)) (hand-beside-torso)))

  ; A3: raise the hand above the table, swivel angle 90 deg
  (:action raise-hand
    :parameters ()
    ;; @gc {Pw theta_sw^g(Pw=above_table.position, theta_sw=90deg)}
    ;; @pc {Os^p(rotation, axis=l), soft}
    :precondition (and (hand-beside-torso) (hand-empty))
    :effect (and (not (hand-beside-torso)) (hand-over-table)))

  ; A4: approach a box from its right side (from between the boxes), ready to sweep it left;
  ; theta_sw 70 deg: the elbow half out, so that the sweep about l stays near the table
  (:action approach-to-move
    :parameters (?b - box)
    ;; @gc {Pw Ow theta_sw^g(
    ;;        Pw=side(?b, [0, -1, 0]) - (hand.depth + 0.01) * [0, 1, 0] - hand.length * [1, 0, 0],
    ;;        Ow=(f=[1, 0, 0], p=[0, 1, 0]),
    ;;        theta_sw=70deg)}
    :precondition (and (hand-over-table) (hand-empty))
    :effect (and (not (hand-over-table)) (ready-to-move ?b)))

  ; A5: move box ?o out of the way of ?b: shoulder still, elbow and wrist turning about l
  ; (-25 deg: the elbow flexes, the palm sweeps leftwards and back)
  (:action move-away
    :parameters (?o - box ?b - box)
    ;; @pc {Os theta_e Ow^p(Os=void, theta_e=(monotonic, S=-25deg),
    ;;                      Ow=(rotation, axis=l, S=-25deg))}
    ;; @carries ?o
    :precondition (and (ready-to-move ?o) (obstructs ?o ?b))
    :effect (and (not (ready-to-move ?o)) (not (obstructs ?o ?b)) (not (path-blocked ?b))
                 (moved-away ?o) (hand-over-table)))

  ; A6: approach a box from its right side, ready to push it leftwards (A5 reversed, soft)
  (:action approach-to-push
    :parameters (?b - box)
    ;; @gc {Pw Ow^g(
    ;;        Pw=side(?b, [0, -1, 0]) - (hand.depth + 0.01) * [0, 1, 0] - hand.length * [1, 0, 0],
    ;;        Ow=(f=[1, 0, 0], p=[0, 1, 0]))}
    ;; @pc {Os theta_e Ow^p(Os=void, theta_e=monotonic, Ow=(rotation, axis=l)), soft}
    :precondition (and (hand-over-table) (hand-empty) (not (pushed-aside ?b)))
    :effect (and (not (hand-over-table)) (ready-to-push ?b)))

  ; A7: push the box leftwards along a straight horizontal line, O_w and theta_sw constant
  (:action push
    :parameters (?b - box)
    ;; @pc {Pw Ow theta_sw^p(Pw=(linear, d=[0, 1, 0], S=0.15), Ow=void, theta_sw=void)}
    ;; @carries ?b
    ;; @on-failure collision(?other) => (obstructs ?other ?b) (path-blocked ?b)
    :precondition (and (ready-to-push ?b) (not (path-blocked ?b)))
    :effect (and (not (ready-to-push ?b)) (pushed-aside ?b) (hand-over-table)))

  ; the hand back above the table from beside a box it was to push
  (:action withdraw
    :parameters (?b - box)
    ;; @gc {Pw theta_sw^g(Pw=above_table.position, theta_sw=90deg)}
    :precondition (ready-to-push ?b)
    :effect (and (not (ready-to-push ?b)) (hand-over-table)))
)
