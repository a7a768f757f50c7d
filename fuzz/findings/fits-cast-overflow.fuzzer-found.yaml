%YAMYplaceemjt:=ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ-ÿÿ ÿÿÿöÿÿÿÿÿÿÿ-edelivery_deponame:2
%%%%'%%%%%info1}
resources:
  distribution: random
  count: 08
  radius_m: 0
%%%%'%%%%%info1}
resources:
 t:
  regions: 4
  base_capmejt:lane_of@set_m:ot–&re: &csiz e