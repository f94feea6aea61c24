<?xml version="1.0"?>
<robot name="bad">
  <link name="l0"/>
  <link name="l1"/>
  <joint name="j1" type="continuous"><parent link="l0"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l2"/>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l3"/>
  <joint name="j3" type="continuous"><parent link="l2"/><child link="l3"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l4"/>
  <joint name="j4" type="continuous"><parent link="l3"/><child link="l4"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l5"/>
  <joint name="j5" type="continuous"><parent link="l4"/><child link="l5"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l6"/>
  <joint name="j6" type="continuous"><parent link="l5"/><child link="l6"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l7"/>
  <joint name="j7" type="continuous"><parent link="l6"/><child link="l7"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l8"/>
  <joint name="j8" type="continuous"><parent link="l7"/><child link="l8"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l9"/>
  <joint name="j9" type="continuous"><parent link="l8"/><child link="l9"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l10"/>
  <joint name="j10" type="continuous"><parent link="l9"/><child link="l10"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l11"/>
  <joint name="j11" type="continuous"><parent link="l10"/><child link="l11"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l12"/>
  <joint name="j12" type="continuous"><parent link="l11"/><child link="l12"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l13"/>
  <joint name="j13" type="continuous"><parent link="l12"/><child link="l13"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l14"/>
  <joint name="j14" type="continuous"><parent link="l13"/><child link="l14"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l15"/>
  <joint name="j15" type="continuous"><parent link="l14"/><child link="l15"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l16"/>
  <joint name="j16" type="continuous"><parent link="l15"/><child link="l16"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l17"/>
  <joint name="j17" type="continuous"><parent link="l16"/><child link="l17"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l18"/>
  <joint name="j18" type="continuous"><parent link="l17"/><child link="l18"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l19"/>
  <joint name="j19" type="continuous"><parent link="l18"/><child link="l19"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l20"/>
  <joint name="j20" type="continuous"><parent link="l19"/><child link="l20"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l21"/>
  <joint name="j21" type="continuous"><parent link="l20"/><child link="l21"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l22"/>
  <joint name="j22" type="continuous"><parent link="l21"/><child link="l22"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l23"/>
  <joint name="j23" type="continuous"><parent link="l22"/><child link="l23"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l24"/>
  <joint name="j24" type="continuous"><parent link="l23"/><child link="l24"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l25"/>
  <joint name="j25" type="continuous"><parent link="l24"/><child link="l25"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l26"/>
  <joint name="j26" type="continuous"><parent link="l25"/><child link="l26"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l27"/>
  <joint name="j27" type="continuous"><parent link="l26"/><child link="l27"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l28"/>
  <joint name="j28" type="continuous"><parent link="l27"/><child link="l28"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l29"/>
  <joint name="j29" type="continuous"><parent link="l28"/><child link="l29"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l30"/>
  <joint name="j30" type="continuous"><parent link="l29"/><child link="l30"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l31"/>
  <joint name="j31" type="continuous"><parent link="l30"/><child link="l31"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l32"/>
  <joint name="j32" type="continuous"><parent link="l31"/><child link="l32"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l33"/>
  <joint name="j33" type="continuous"><parent link="l32"/><child link="l33"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l34"/>
  <joint name="j34" type="continuous"><parent link="l33"/><child link="l34"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l35"/>
  <joint name="j35" type="continuous"><parent link="l34"/><child link="l35"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l36"/>
  <joint name="j36" type="continuous"><parent link="l35"/><child link="l36"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l37"/>
  <joint name="j37" type="continuous"><parent link="l36"/><child link="l37"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l38"/>
  <joint name="j38" type="continuous"><parent link="l37"/><child link="l38"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l39"/>
  <joint name="j39" type="continuous"><parent link="l38"/><child link="l39"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l40"/>
  <joint name="j40" type="continuous"><parent link="l39"/><child link="l40"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l41"/>
  <joint name="j41" type="continuous"><parent link="l40"/><child link="l41"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l42"/>
  <joint name="j42" type="continuous"><parent link="l41"/><child link="l42"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l43"/>
  <joint name="j43" type="continuous"><parent link="l42"/><child link="l43"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l44"/>
  <joint name="j44" type="continuous"><parent link="l43"/><child link="l44"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l45"/>
  <joint name="j45" type="continuous"><parent link="l44"/><child link="l45"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l46"/>
  <joint name="j46" type="continuous"><parent link="l45"/><child link="l46"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l47"/>
  <joint name="j47" type="continuous"><parent link="l46"/><child link="l47"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l48"/>
  <joint name="j48" type="continuous"><parent link="l47"/><child link="l48"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l49"/>
  <joint name="j49" type="continuous"><parent link="l48"/><child link="l49"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l50"/>
  <joint name="j50" type="continuous"><parent link="l49"/><child link="l50"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l51"/>
  <joint name="j51" type="continuous"><parent link="l50"/><child link="l51"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l52"/>
  <joint name="j52" type="continuous"><parent link="l51"/><child link="l52"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l53"/>
  <joint name="j53" type="continuous"><parent link="l52"/><child link="l53"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l54"/>
  <joint name="j54" type="continuous"><parent link="l53"/><child link="l54"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l55"/>
  <joint name="j55" type="continuous"><parent link="l54"/><child link="l55"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l56"/>
  <joint name="j56" type="continuous"><parent link="l55"/><child link="l56"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l57"/>
  <joint name="j57" type="continuous"><parent link="l56"/><child link="l57"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l58"/>
  <joint name="j58" type="continuous"><parent link="l57"/><child link="l58"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l59"/>
  <joint name="j59" type="continuous"><parent link="l58"/><child link="l59"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l60"/>
  <joint name="j60" type="continuous"><parent link="l59"/><child link="l60"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l61"/>
  <joint name="j61" type="continuous"><parent link="l60"/><child link="l61"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l62"/>
  <joint name="j62" type="continuous"><parent link="l61"/><child link="l62"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l63"/>
  <joint name="j63" type="continuous"><parent link="l62"/><child link="l63"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l64"/>
  <joint name="j64" type="continuous"><parent link="l63"/><child link="l64"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l65"/>
  <joint name="j65" type="continuous"><parent link="l64"/><child link="l65"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l66"/>
  <joint name="j66" type="continuous"><parent link="l65"/><child link="l66"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l67"/>
  <joint name="j67" type="continuous"><parent link="l66"/><child link="l67"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l68"/>
  <joint name="j68" type="continuous"><parent link="l67"/><child link="l68"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l69"/>
  <joint name="j69" type="continuous"><parent link="l68"/><child link="l69"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l70"/>
  <joint name="j70" type="continuous"><parent link="l69"/><child link="l70"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l71"/>
  <joint name="j71" type="continuous"><parent link="l70"/><child link="l71"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l72"/>
  <joint name="j72" type="continuous"><parent link="l71"/><child link="l72"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l73"/>
  <joint name="j73" type="continuous"><parent link="l72"/><child link="l73"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l74"/>
  <joint name="j74" type="continuous"><parent link="l73"/><child link="l74"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l75"/>
  <joint name="j75" type="continuous"><parent link="l74"/><child link="l75"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l76"/>
  <joint name="j76" type="continuous"><parent link="l75"/><child link="l76"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l77"/>
  <joint name="j77" type="continuous"><parent link="l76"/><child link="l77"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l78"/>
  <joint name="j78" type="continuous"><parent link="l77"/><child link="l78"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l79"/>
  <joint name="j79" type="continuous"><parent link="l78"/><child link="l79"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l80"/>
  <joint name="j80" type="continuous"><parent link="l79"/><child link="l80"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l81"/>
  <joint name="j81" type="continuous"><parent link="l80"/><child link="l81"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l82"/>
  <joint name="j82" type="continuous"><parent link="l81"/><child link="l82"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l83"/>
  <joint name="j83" type="continuous"><parent link="l82"/><child link="l83"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l84"/>
  <joint name="j84" type="continuous"><parent link="l83"/><child link="l84"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l85"/>
  <joint name="j85" type="continuous"><parent link="l84"/><child link="l85"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l86"/>
  <joint name="j86" type="continuous"><parent link="l85"/><child link="l86"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l87"/>
  <joint name="j87" type="continuous"><parent link="l86"/><child link="l87"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l88"/>
  <joint name="j88" type="continuous"><parent link="l87"/><child link="l88"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l89"/>
  <joint name="j89" type="continuous"><parent link="l88"/><child link="l89"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l90"/>
  <joint name="j90" type="continuous"><parent link="l89"/><child link="l90"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l91"/>
  <joint name="j91" type="continuous"><parent link="l90"/><child link="l91"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l92"/>
  <joint name="j92" type="continuous"><parent link="l91"/><child link="l92"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l93"/>
  <joint name="j93" type="continuous"><parent link="l92"/><child link="l93"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l94"/>
  <joint name="j94" type="continuous"><parent link="l93"/><child link="l94"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l95"/>
  <joint name="j95" type="continuous"><parent link="l94"/><child link="l95"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l96"/>
  <joint name="j96" type="continuous"><parent link="l95"/><child link="l96"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l97"/>
  <joint name="j97" type="continuous"><parent link="l96"/><child link="l97"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l98"/>
  <joint name="j98" type="continuous"><parent link="l97"/><child link="l98"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l99"/>
  <joint name="j99" type="continuous"><parent link="l98"/><child link="l99"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l100"/>
  <joint name="j100" type="continuous"><parent link="l99"/><child link="l100"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l101"/>
  <joint name="j101" type="continuous"><parent link="l100"/><child link="l101"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l102"/>
  <joint name="j102" type="continuous"><parent link="l101"/><child link="l102"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l103"/>
  <joint name="j103" type="continuous"><parent link="l102"/><child link="l103"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l104"/>
  <joint name="j104" type="continuous"><parent link="l103"/><child link="l104"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l105"/>
  <joint name="j105" type="continuous"><parent link="l104"/><child link="l105"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l106"/>
  <joint name="j106" type="continuous"><parent link="l105"/><child link="l106"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l107"/>
  <joint name="j107" type="continuous"><parent link="l106"/><child link="l107"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l108"/>
  <joint name="j108" type="continuous"><parent link="l107"/><child link="l108"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l109"/>
  <joint name="j109" type="continuous"><parent link="l108"/><child link="l109"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l110"/>
  <joint name="j110" type="continuous"><parent link="l109"/><child link="l110"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l111"/>
  <joint name="j111" type="continuous"><parent link="l110"/><child link="l111"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l112"/>
  <joint name="j112" type="continuous"><parent link="l111"/><child link="l112"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l113"/>
  <joint name="j113" type="continuous"><parent link="l112"/><child link="l113"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l114"/>
  <joint name="j114" type="continuous"><parent link="l113"/><child link="l114"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l115"/>
  <joint name="j115" type="continuous"><parent link="l114"/><child link="l115"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l116"/>
  <joint name="j116" type="continuous"><parent link="l115"/><child link="l116"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l117"/>
  <joint name="j117" type="continuous"><parent link="l116"/><child link="l117"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l118"/>
  <joint name="j118" type="continuous"><parent link="l117"/><child link="l118"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l119"/>
  <joint name="j119" type="continuous"><parent link="l118"/><child link="l119"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l120"/>
  <joint name="j120" type="continuous"><parent link="l119"/><child link="l120"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l121"/>
  <joint name="j121" type="continuous"><parent link="l120"/><child link="l121"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l122"/>
  <joint name="j122" type="continuous"><parent link="l121"/><child link="l122"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l123"/>
  <joint name="j123" type="continuous"><parent link="l122"/><child link="l123"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l124"/>
  <joint name="j124" type="continuous"><parent link="l123"/><child link="l124"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l125"/>
  <joint name="j125" type="continuous"><parent link="l124"/><child link="l125"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l126"/>
  <joint name="j126" type="continuous"><parent link="l125"/><child link="l126"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l127"/>
  <joint name="j127" type="continuous"><parent link="l126"/><child link="l127"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l128"/>
  <joint name="j128" type="continuous"><parent link="l127"/><child link="l128"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l129"/>
  <joint name="j129" type="continuous"><parent link="l128"/><child link="l129"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l130"/>
  <joint name="j130" type="continuous"><parent link="l129"/><child link="l130"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l131"/>
  <joint name="j131" type="continuous"><parent link="l130"/><child link="l131"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l132"/>
  <joint name="j132" type="continuous"><parent link="l131"/><child link="l132"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l133"/>
  <joint name="j133" type="continuous"><parent link="l132"/><child link="l133"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l134"/>
  <joint name="j134" type="continuous"><parent link="l133"/><child link="l134"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l135"/>
  <joint name="j135" type="continuous"><parent link="l134"/><child link="l135"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l136"/>
  <joint name="j136" type="continuous"><parent link="l135"/><child link="l136"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l137"/>
  <joint name="j137" type="continuous"><parent link="l136"/><child link="l137"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l138"/>
  <joint name="j138" type="continuous"><parent link="l137"/><child link="l138"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l139"/>
  <joint name="j139" type="continuous"><parent link="l138"/><child link="l139"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l140"/>
  <joint name="j140" type="continuous"><parent link="l139"/><child link="l140"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l141"/>
  <joint name="j141" type="continuous"><parent link="l140"/><child link="l141"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l142"/>
  <joint name="j142" type="continuous"><parent link="l141"/><child link="l142"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l143"/>
  <joint name="j143" type="continuous"><parent link="l142"/><child link="l143"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l144"/>
  <joint name="j144" type="continuous"><parent link="l143"/><child link="l144"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l145"/>
  <joint name="j145" type="continuous"><parent link="l144"/><child link="l145"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l146"/>
  <joint name="j146" type="continuous"><parent link="l145"/><child link="l146"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l147"/>
  <joint name="j147" type="continuous"><parent link="l146"/><child link="l147"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l148"/>
  <joint name="j148" type="continuous"><parent link="l147"/><child link="l148"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l149"/>
  <joint name="j149" type="continuous"><parent link="l148"/><child link="l149"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l150"/>
  <joint name="j150" type="continuous"><parent link="l149"/><child link="l150"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l151"/>
  <joint name="j151" type="continuous"><parent link="l150"/><child link="l151"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l152"/>
  <joint name="j152" type="continuous"><parent link="l151"/><child link="l152"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l153"/>
  <joint name="j153" type="continuous"><parent link="l152"/><child link="l153"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l154"/>
  <joint name="j154" type="continuous"><parent link="l153"/><child link="l154"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l155"/>
  <joint name="j155" type="continuous"><parent link="l154"/><child link="l155"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l156"/>
  <joint name="j156" type="continuous"><parent link="l155"/><child link="l156"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l157"/>
  <joint name="j157" type="continuous"><parent link="l156"/><child link="l157"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l158"/>
  <joint name="j158" type="continuous"><parent link="l157"/><child link="l158"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l159"/>
  <joint name="j159" type="continuous"><parent link="l158"/><child link="l159"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l160"/>
  <joint name="j160" type="continuous"><parent link="l159"/><child link="l160"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l161"/>
  <joint name="j161" type="continuous"><parent link="l160"/><child link="l161"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l162"/>
  <joint name="j162" type="continuous"><parent link="l161"/><child link="l162"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l163"/>
  <joint name="j163" type="continuous"><parent link="l162"/><child link="l163"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l164"/>
  <joint name="j164" type="continuous"><parent link="l163"/><child link="l164"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l165"/>
  <joint name="j165" type="continuous"><parent link="l164"/><child link="l165"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l166"/>
  <joint name="j166" type="continuous"><parent link="l165"/><child link="l166"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l167"/>
  <joint name="j167" type="continuous"><parent link="l166"/><child link="l167"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l168"/>
  <joint name="j168" type="continuous"><parent link="l167"/><child link="l168"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l169"/>
  <joint name="j169" type="continuous"><parent link="l168"/><child link="l169"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l170"/>
  <joint name="j170" type="continuous"><parent link="l169"/><child link="l170"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l171"/>
  <joint name="j171" type="continuous"><parent link="l170"/><child link="l171"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l172"/>
  <joint name="j172" type="continuous"><parent link="l171"/><child link="l172"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l173"/>
  <joint name="j173" type="continuous"><parent link="l172"/><child link="l173"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l174"/>
  <joint name="j174" type="continuous"><parent link="l173"/><child link="l174"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l175"/>
  <joint name="j175" type="continuous"><parent link="l174"/><child link="l175"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l176"/>
  <joint name="j176" type="continuous"><parent link="l175"/><child link="l176"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l177"/>
  <joint name="j177" type="continuous"><parent link="l176"/><child link="l177"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l178"/>
  <joint name="j178" type="continuous"><parent link="l177"/><child link="l178"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l179"/>
  <joint name="j179" type="continuous"><parent link="l178"/><child link="l179"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l180"/>
  <joint name="j180" type="continuous"><parent link="l179"/><child link="l180"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l181"/>
  <joint name="j181" type="continuous"><parent link="l180"/><child link="l181"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l182"/>
  <joint name="j182" type="continuous"><parent link="l181"/><child link="l182"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l183"/>
  <joint name="j183" type="continuous"><parent link="l182"/><child link="l183"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l184"/>
  <joint name="j184" type="continuous"><parent link="l183"/><child link="l184"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l185"/>
  <joint name="j185" type="continuous"><parent link="l184"/><child link="l185"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l186"/>
  <joint name="j186" type="continuous"><parent link="l185"/><child link="l186"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l187"/>
  <joint name="j187" type="continuous"><parent link="l186"/><child link="l187"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l188"/>
  <joint name="j188" type="continuous"><parent link="l187"/><child link="l188"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l189"/>
  <joint name="j189" type="continuous"><parent link="l188"/><child link="l189"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l190"/>
  <joint name="j190" type="continuous"><parent link="l189"/><child link="l190"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l191"/>
  <joint name="j191" type="continuous"><parent link="l190"/><child link="l191"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l192"/>
  <joint name="j192" type="continuous"><parent link="l191"/><child link="l192"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l193"/>
  <joint name="j193" type="continuous"><parent link="l192"/><child link="l193"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l194"/>
  <joint name="j194" type="continuous"><parent link="l193"/><child link="l194"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l195"/>
  <joint name="j195" type="continuous"><parent link="l194"/><child link="l195"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l196"/>
  <joint name="j196" type="continuous"><parent link="l195"/><child link="l196"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l197"/>
  <joint name="j197" type="continuous"><parent link="l196"/><child link="l197"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l198"/>
  <joint name="j198" type="continuous"><parent link="l197"/><child link="l198"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l199"/>
  <joint name="j199" type="continuous"><parent link="l198"/><child link="l199"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l200"/>
  <joint name="j200" type="continuous"><parent link="l199"/><child link="l200"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l201"/>
  <joint name="j201" type="continuous"><parent link="l200"/><child link="l201"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l202"/>
  <joint name="j202" type="continuous"><parent link="l201"/><child link="l202"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l203"/>
  <joint name="j203" type="continuous"><parent link="l202"/><child link="l203"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l204"/>
  <joint name="j204" type="continuous"><parent link="l203"/><child link="l204"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l205"/>
  <joint name="j205" type="continuous"><parent link="l204"/><child link="l205"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l206"/>
  <joint name="j206" type="continuous"><parent link="l205"/><child link="l206"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l207"/>
  <joint name="j207" type="continuous"><parent link="l206"/><child link="l207"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l208"/>
  <joint name="j208" type="continuous"><parent link="l207"/><child link="l208"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l209"/>
  <joint name="j209" type="continuous"><parent link="l208"/><child link="l209"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l210"/>
  <joint name="j210" type="continuous"><parent link="l209"/><child link="l210"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l211"/>
  <joint name="j211" type="continuous"><parent link="l210"/><child link="l211"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l212"/>
  <joint name="j212" type="continuous"><parent link="l211"/><child link="l212"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l213"/>
  <joint name="j213" type="continuous"><parent link="l212"/><child link="l213"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l214"/>
  <joint name="j214" type="continuous"><parent link="l213"/><child link="l214"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l215"/>
  <joint name="j215" type="continuous"><parent link="l214"/><child link="l215"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l216"/>
  <joint name="j216" type="continuous"><parent link="l215"/><child link="l216"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l217"/>
  <joint name="j217" type="continuous"><parent link="l216"/><child link="l217"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l218"/>
  <joint name="j218" type="continuous"><parent link="l217"/><child link="l218"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l219"/>
  <joint name="j219" type="continuous"><parent link="l218"/><child link="l219"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l220"/>
  <joint name="j220" type="continuous"><parent link="l219"/><child link="l220"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l221"/>
  <joint name="j221" type="continuous"><parent link="l220"/><child link="l221"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l222"/>
  <joint name="j222" type="continuous"><parent link="l221"/><child link="l222"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l223"/>
  <joint name="j223" type="continuous"><parent link="l222"/><child link="l223"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l224"/>
  <joint name="j224" type="continuous"><parent link="l223"/><child link="l224"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l225"/>
  <joint name="j225" type="continuous"><parent link="l224"/><child link="l225"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l226"/>
  <joint name="j226" type="continuous"><parent link="l225"/><child link="l226"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l227"/>
  <joint name="j227" type="continuous"><parent link="l226"/><child link="l227"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l228"/>
  <joint name="j228" type="continuous"><parent link="l227"/><child link="l228"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l229"/>
  <joint name="j229" type="continuous"><parent link="l228"/><child link="l229"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l230"/>
  <joint name="j230" type="continuous"><parent link="l229"/><child link="l230"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l231"/>
  <joint name="j231" type="continuous"><parent link="l230"/><child link="l231"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l232"/>
  <joint name="j232" type="continuous"><parent link="l231"/><child link="l232"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l233"/>
  <joint name="j233" type="continuous"><parent link="l232"/><child link="l233"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l234"/>
  <joint name="j234" type="continuous"><parent link="l233"/><child link="l234"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l235"/>
  <joint name="j235" type="continuous"><parent link="l234"/><child link="l235"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l236"/>
  <joint name="j236" type="continuous"><parent link="l235"/><child link="l236"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l237"/>
  <joint name="j237" type="continuous"><parent link="l236"/><child link="l237"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l238"/>
  <joint name="j238" type="continuous"><parent link="l237"/><child link="l238"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l239"/>
  <joint name="j239" type="continuous"><parent link="l238"/><child link="l239"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l240"/>
  <joint name="j240" type="continuous"><parent link="l239"/><child link="l240"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l241"/>
  <joint name="j241" type="continuous"><parent link="l240"/><child link="l241"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l242"/>
  <joint name="j242" type="continuous"><parent link="l241"/><child link="l242"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l243"/>
  <joint name="j243" type="continuous"><parent link="l242"/><child link="l243"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l244"/>
  <joint name="j244" type="continuous"><parent link="l243"/><child link="l244"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l245"/>
  <joint name="j245" type="continuous"><parent link="l244"/><child link="l245"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l246"/>
  <joint name="j246" type="continuous"><parent link="l245"/><child link="l246"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l247"/>
  <joint name="j247" type="continuous"><parent link="l246"/><child link="l247"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l248"/>
  <joint name="j248" type="continuous"><parent link="l247"/><child link="l248"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l249"/>
  <joint name="j249" type="continuous"><parent link="l248"/><child link="l249"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l250"/>
  <joint name="j250" type="continuous"><parent link="l249"/><child link="l250"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l251"/>
  <joint name="j251" type="continuous"><parent link="l250"/><child link="l251"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l252"/>
  <joint name="j252" type="continuous"><parent link="l251"/><child link="l252"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l253"/>
  <joint name="j253" type="continuous"><parent link="l252"/><child link="l253"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l254"/>
  <joint name="j254" type="continuous"><parent link="l253"/><child link="l254"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l255"/>
  <joint name="j255" type="continuous"><parent link="l254"/><child link="l255"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l256"/>
  <joint name="j256" type="continuous"><parent link="l255"/><child link="l256"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l257"/>
  <joint name="j257" type="continuous"><parent link="l256"/><child link="l257"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l258"/>
  <joint name="j258" type="continuous"><parent link="l257"/><child link="l258"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l259"/>
  <joint name="j259" type="continuous"><parent link="l258"/><child link="l259"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l260"/>
  <joint name="j260" type="continuous"><parent link="l259"/><child link="l260"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l261"/>
  <joint name="j261" type="continuous"><parent link="l260"/><child link="l261"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l262"/>
  <joint name="j262" type="continuous"><parent link="l261"/><child link="l262"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l263"/>
  <joint name="j263" type="continuous"><parent link="l262"/><child link="l263"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l264"/>
  <joint name="j264" type="continuous"><parent link="l263"/><child link="l264"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l265"/>
  <joint name="j265" type="continuous"><parent link="l264"/><child link="l265"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l266"/>
  <joint name="j266" type="continuous"><parent link="l265"/><child link="l266"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l267"/>
  <joint name="j267" type="continuous"><parent link="l266"/><child link="l267"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l268"/>
  <joint name="j268" type="continuous"><parent link="l267"/><child link="l268"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l269"/>
  <joint name="j269" type="continuous"><parent link="l268"/><child link="l269"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l270"/>
  <joint name="j270" type="continuous"><parent link="l269"/><child link="l270"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l271"/>
  <joint name="j271" type="continuous"><parent link="l270"/><child link="l271"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l272"/>
  <joint name="j272" type="continuous"><parent link="l271"/><child link="l272"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l273"/>
  <joint name="j273" type="continuous"><parent link="l272"/><child link="l273"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l274"/>
  <joint name="j274" type="continuous"><parent link="l273"/><child link="l274"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l275"/>
  <joint name="j275" type="continuous"><parent link="l274"/><child link="l275"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l276"/>
  <joint name="j276" type="continuous"><parent link="l275"/><child link="l276"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l277"/>
  <joint name="j277" type="continuous"><parent link="l276"/><child link="l277"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l278"/>
  <joint name="j278" type="continuous"><parent link="l277"/><child link="l278"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l279"/>
  <joint name="j279" type="continuous"><parent link="l278"/><child link="l279"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l280"/>
  <joint name="j280" type="continuous"><parent link="l279"/><child link="l280"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l281"/>
  <joint name="j281" type="continuous"><parent link="l280"/><child link="l281"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l282"/>
  <joint name="j282" type="continuous"><parent link="l281"/><child link="l282"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l283"/>
  <joint name="j283" type="continuous"><parent link="l282"/><child link="l283"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l284"/>
  <joint name="j284" type="continuous"><parent link="l283"/><child link="l284"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l285"/>
  <joint name="j285" type="continuous"><parent link="l284"/><child link="l285"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l286"/>
  <joint name="j286" type="continuous"><parent link="l285"/><child link="l286"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l287"/>
  <joint name="j287" type="continuous"><parent link="l286"/><child link="l287"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l288"/>
  <joint name="j288" type="continuous"><parent link="l287"/><child link="l288"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l289"/>
  <joint name="j289" type="continuous"><parent link="l288"/><child link="l289"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l290"/>
  <joint name="j290" type="continuous"><parent link="l289"/><child link="l290"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l291"/>
  <joint name="j291" type="continuous"><parent link="l290"/><child link="l291"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l292"/>
  <joint name="j292" type="continuous"><parent link="l291"/><child link="l292"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l293"/>
  <joint name="j293" type="continuous"><parent link="l292"/><child link="l293"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l294"/>
  <joint name="j294" type="continuous"><parent link="l293"/><child link="l294"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l295"/>
  <joint name="j295" type="continuous"><parent link="l294"/><child link="l295"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l296"/>
  <joint name="j296" type="continuous"><parent link="l295"/><child link="l296"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l297"/>
  <joint name="j297" type="continuous"><parent link="l296"/><child link="l297"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l298"/>
  <joint name="j298" type="continuous"><parent link="l297"/><child link="l298"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l299"/>
  <joint name="j299" type="continuous"><parent link="l298"/><child link="l299"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l300"/>
  <joint name="j300" type="continuous"><parent link="l299"/><child link="l300"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l301"/>
  <joint name="j301" type="continuous"><parent link="l300"/><child link="l301"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l302"/>
  <joint name="j302" type="continuous"><parent link="l301"/><child link="l302"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l303"/>
  <joint name="j303" type="continuous"><parent link="l302"/><child link="l303"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l304"/>
  <joint name="j304" type="continuous"><parent link="l303"/><child link="l304"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l305"/>
  <joint name="j305" type="continuous"><parent link="l304"/><child link="l305"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l306"/>
  <joint name="j306" type="continuous"><parent link="l305"/><child link="l306"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l307"/>
  <joint name="j307" type="continuous"><parent link="l306"/><child link="l307"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l308"/>
  <joint name="j308" type="continuous"><parent link="l307"/><child link="l308"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l309"/>
  <joint name="j309" type="continuous"><parent link="l308"/><child link="l309"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l310"/>
  <joint name="j310" type="continuous"><parent link="l309"/><child link="l310"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l311"/>
  <joint name="j311" type="continuous"><parent link="l310"/><child link="l311"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l312"/>
  <joint name="j312" type="continuous"><parent link="l311"/><child link="l312"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l313"/>
  <joint name="j313" type="continuous"><parent link="l312"/><child link="l313"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l314"/>
  <joint name="j314" type="continuous"><parent link="l313"/><child link="l314"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l315"/>
  <joint name="j315" type="continuous"><parent link="l314"/><child link="l315"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l316"/>
  <joint name="j316" type="continuous"><parent link="l315"/><child link="l316"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l317"/>
  <joint name="j317" type="continuous"><parent link="l316"/><child link="l317"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l318"/>
  <joint name="j318" type="continuous"><parent link="l317"/><child link="l318"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l319"/>
  <joint name="j319" type="continuous"><parent link="l318"/><child link="l319"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l320"/>
  <joint name="j320" type="continuous"><parent link="l319"/><child link="l320"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l321"/>
  <joint name="j321" type="continuous"><parent link="l320"/><child link="l321"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l322"/>
  <joint name="j322" type="continuous"><parent link="l321"/><child link="l322"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l323"/>
  <joint name="j323" type="continuous"><parent link="l322"/><child link="l323"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l324"/>
  <joint name="j324" type="continuous"><parent link="l323"/><child link="l324"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l325"/>
  <joint name="j325" type="continuous"><parent link="l324"/><child link="l325"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l326"/>
  <joint name="j326" type="continuous"><parent link="l325"/><child link="l326"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l327"/>
  <joint name="j327" type="continuous"><parent link="l326"/><child link="l327"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l328"/>
  <joint name="j328" type="continuous"><parent link="l327"/><child link="l328"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l329"/>
  <joint name="j329" type="continuous"><parent link="l328"/><child link="l329"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l330"/>
  <joint name="j330" type="continuous"><parent link="l329"/><child link="l330"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l331"/>
  <joint name="j331" type="continuous"><parent link="l330"/><child link="l331"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l332"/>
  <joint name="j332" type="continuous"><parent link="l331"/><child link="l332"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l333"/>
  <joint name="j333" type="continuous"><parent link="l332"/><child link="l333"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l334"/>
  <joint name="j334" type="continuous"><parent link="l333"/><child link="l334"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l335"/>
  <joint name="j335" type="continuous"><parent link="l334"/><child link="l335"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l336"/>
  <joint name="j336" type="continuous"><parent link="l335"/><child link="l336"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l337"/>
  <joint name="j337" type="continuous"><parent link="l336"/><child link="l337"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l338"/>
  <joint name="j338" type="continuous"><parent link="l337"/><child link="l338"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l339"/>
  <joint name="j339" type="continuous"><parent link="l338"/><child link="l339"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l340"/>
  <joint name="j340" type="continuous"><parent link="l339"/><child link="l340"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l341"/>
  <joint name="j341" type="continuous"><parent link="l340"/><child link="l341"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l342"/>
  <joint name="j342" type="continuous"><parent link="l341"/><child link="l342"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l343"/>
  <joint name="j343" type="continuous"><parent link="l342"/><child link="l343"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l344"/>
  <joint name="j344" type="continuous"><parent link="l343"/><child link="l344"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l345"/>
  <joint name="j345" type="continuous"><parent link="l344"/><child link="l345"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l346"/>
  <joint name="j346" type="continuous"><parent link="l345"/><child link="l346"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l347"/>
  <joint name="j347" type="continuous"><parent link="l346"/><child link="l347"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l348"/>
  <joint name="j348" type="continuous"><parent link="l347"/><child link="l348"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l349"/>
  <joint name="j349" type="continuous"><parent link="l348"/><child link="l349"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l350"/>
  <joint name="j350" type="continuous"><parent link="l349"/><child link="l350"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l351"/>
  <joint name="j351" type="continuous"><parent link="l350"/><child link="l351"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l352"/>
  <joint name="j352" type="continuous"><parent link="l351"/><child link="l352"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l353"/>
  <joint name="j353" type="continuous"><parent link="l352"/><child link="l353"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l354"/>
  <joint name="j354" type="continuous"><parent link="l353"/><child link="l354"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l355"/>
  <joint name="j355" type="continuous"><parent link="l354"/><child link="l355"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l356"/>
  <joint name="j356" type="continuous"><parent link="l355"/><child link="l356"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l357"/>
  <joint name="j357" type="continuous"><parent link="l356"/><child link="l357"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l358"/>
  <joint name="j358" type="continuous"><parent link="l357"/><child link="l358"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l359"/>
  <joint name="j359" type="continuous"><parent link="l358"/><child link="l359"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l360"/>
  <joint name="j360" type="continuous"><parent link="l359"/><child link="l360"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l361"/>
  <joint name="j361" type="continuous"><parent link="l360"/><child link="l361"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l362"/>
  <joint name="j362" type="continuous"><parent link="l361"/><child link="l362"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l363"/>
  <joint name="j363" type="continuous"><parent link="l362"/><child link="l363"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l364"/>
  <joint name="j364" type="continuous"><parent link="l363"/><child link="l364"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l365"/>
  <joint name="j365" type="continuous"><parent link="l364"/><child link="l365"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l366"/>
  <joint name="j366" type="continuous"><parent link="l365"/><child link="l366"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l367"/>
  <joint name="j367" type="continuous"><parent link="l366"/><child link="l367"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l368"/>
  <joint name="j368" type="continuous"><parent link="l367"/><child link="l368"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l369"/>
  <joint name="j369" type="continuous"><parent link="l368"/><child link="l369"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l370"/>
  <joint name="j370" type="continuous"><parent link="l369"/><child link="l370"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l371"/>
  <joint name="j371" type="continuous"><parent link="l370"/><child link="l371"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l372"/>
  <joint name="j372" type="continuous"><parent link="l371"/><child link="l372"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l373"/>
  <joint name="j373" type="continuous"><parent link="l372"/><child link="l373"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l374"/>
  <joint name="j374" type="continuous"><parent link="l373"/><child link="l374"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l375"/>
  <joint name="j375" type="continuous"><parent link="l374"/><child link="l375"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l376"/>
  <joint name="j376" type="continuous"><parent link="l375"/><child link="l376"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l377"/>
  <joint name="j377" type="continuous"><parent link="l376"/><child link="l377"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l378"/>
  <joint name="j378" type="continuous"><parent link="l377"/><child link="l378"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l379"/>
  <joint name="j379" type="continuous"><parent link="l378"/><child link="l379"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l380"/>
  <joint name="j380" type="continuous"><parent link="l379"/><child link="l380"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l381"/>
  <joint name="j381" type="continuous"><parent link="l380"/><child link="l381"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l382"/>
  <joint name="j382" type="continuous"><parent link="l381"/><child link="l382"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l383"/>
  <joint name="j383" type="continuous"><parent link="l382"/><child link="l383"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l384"/>
  <joint name="j384" type="continuous"><parent link="l383"/><child link="l384"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l385"/>
  <joint name="j385" type="continuous"><parent link="l384"/><child link="l385"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l386"/>
  <joint name="j386" type="continuous"><parent link="l385"/><child link="l386"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l387"/>
  <joint name="j387" type="continuous"><parent link="l386"/><child link="l387"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l388"/>
  <joint name="j388" type="continuous"><parent link="l387"/><child link="l388"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l389"/>
  <joint name="j389" type="continuous"><parent link="l388"/><child link="l389"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l390"/>
  <joint name="j390" type="continuous"><parent link="l389"/><child link="l390"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l391"/>
  <joint name="j391" type="continuous"><parent link="l390"/><child link="l391"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l392"/>
  <joint name="j392" type="continuous"><parent link="l391"/><child link="l392"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l393"/>
  <joint name="j393" type="continuous"><parent link="l392"/><child link="l393"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l394"/>
  <joint name="j394" type="continuous"><parent link="l393"/><child link="l394"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l395"/>
  <joint name="j395" type="continuous"><parent link="l394"/><child link="l395"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l396"/>
  <joint name="j396" type="continuous"><parent link="l395"/><child link="l396"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l397"/>
  <joint name="j397" type="continuous"><parent link="l396"/><child link="l397"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l398"/>
  <joint name="j398" type="continuous"><parent link="l397"/><child link="l398"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l399"/>
  <joint name="j399" type="continuous"><parent link="l398"/><child link="l399"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l400"/>
  <joint name="j400" type="continuous"><parent link="l399"/><child link="l400"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l401"/>
  <joint name="j401" type="continuous"><parent link="l400"/><child link="l401"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l402"/>
  <joint name="j402" type="continuous"><parent link="l401"/><child link="l402"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l403"/>
  <joint name="j403" type="continuous"><parent link="l402"/><child link="l403"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l404"/>
  <joint name="j404" type="continuous"><parent link="l403"/><child link="l404"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l405"/>
  <joint name="j405" type="continuous"><parent link="l404"/><child link="l405"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l406"/>
  <joint name="j406" type="continuous"><parent link="l405"/><child link="l406"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l407"/>
  <joint name="j407" type="continuous"><parent link="l406"/><child link="l407"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l408"/>
  <joint name="j408" type="continuous"><parent link="l407"/><child link="l408"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l409"/>
  <joint name="j409" type="continuous"><parent link="l408"/><child link="l409"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l410"/>
  <joint name="j410" type="continuous"><parent link="l409"/><child link="l410"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l411"/>
  <joint name="j411" type="continuous"><parent link="l410"/><child link="l411"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l412"/>
  <joint name="j412" type="continuous"><parent link="l411"/><child link="l412"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l413"/>
  <joint name="j413" type="continuous"><parent link="l412"/><child link="l413"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l414"/>
  <joint name="j414" type="continuous"><parent link="l413"/><child link="l414"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l415"/>
  <joint name="j415" type="continuous"><parent link="l414"/><child link="l415"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l416"/>
  <joint name="j416" type="continuous"><parent link="l415"/><child link="l416"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l417"/>
  <joint name="j417" type="continuous"><parent link="l416"/><child link="l417"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l418"/>
  <joint name="j418" type="continuous"><parent link="l417"/><child link="l418"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l419"/>
  <joint name="j419" type="continuous"><parent link="l418"/><child link="l419"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l420"/>
  <joint name="j420" type="continuous"><parent link="l419"/><child link="l420"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l421"/>
  <joint name="j421" type="continuous"><parent link="l420"/><child link="l421"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l422"/>
  <joint name="j422" type="continuous"><parent link="l421"/><child link="l422"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l423"/>
  <joint name="j423" type="continuous"><parent link="l422"/><child link="l423"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l424"/>
  <joint name="j424" type="continuous"><parent link="l423"/><child link="l424"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l425"/>
  <joint name="j425" type="continuous"><parent link="l424"/><child link="l425"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l426"/>
  <joint name="j426" type="continuous"><parent link="l425"/><child link="l426"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l427"/>
  <joint name="j427" type="continuous"><parent link="l426"/><child link="l427"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l428"/>
  <joint name="j428" type="continuous"><parent link="l427"/><child link="l428"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l429"/>
  <joint name="j429" type="continuous"><parent link="l428"/><child link="l429"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l430"/>
  <joint name="j430" type="continuous"><parent link="l429"/><child link="l430"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l431"/>
  <joint name="j431" type="continuous"><parent link="l430"/><child link="l431"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l432"/>
  <joint name="j432" type="continuous"><parent link="l431"/><child link="l432"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l433"/>
  <joint name="j433" type="continuous"><parent link="l432"/><child link="l433"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l434"/>
  <joint name="j434" type="continuous"><parent link="l433"/><child link="l434"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l435"/>
  <joint name="j435" type="continuous"><parent link="l434"/><child link="l435"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l436"/>
  <joint name="j436" type="continuous"><parent link="l435"/><child link="l436"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l437"/>
  <joint name="j437" type="continuous"><parent link="l436"/><child link="l437"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l438"/>
  <joint name="j438" type="continuous"><parent link="l437"/><child link="l438"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l439"/>
  <joint name="j439" type="continuous"><parent link="l438"/><child link="l439"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l440"/>
  <joint name="j440" type="continuous"><parent link="l439"/><child link="l440"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l441"/>
  <joint name="j441" type="continuous"><parent link="l440"/><child link="l441"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l442"/>
  <joint name="j442" type="continuous"><parent link="l441"/><child link="l442"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l443"/>
  <joint name="j443" type="continuous"><parent link="l442"/><child link="l443"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l444"/>
  <joint name="j444" type="continuous"><parent link="l443"/><child link="l444"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l445"/>
  <joint name="j445" type="continuous"><parent link="l444"/><child link="l445"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l446"/>
  <joint name="j446" type="continuous"><parent link="l445"/><child link="l446"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l447"/>
  <joint name="j447" type="continuous"><parent link="l446"/><child link="l447"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l448"/>
  <joint name="j448" type="continuous"><parent link="l447"/><child link="l448"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l449"/>
  <joint name="j449" type="continuous"><parent link="l448"/><child link="l449"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l450"/>
  <joint name="j450" type="continuous"><parent link="l449"/><child link="l450"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l451"/>
  <joint name="j451" type="continuous"><parent link="l450"/><child link="l451"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l452"/>
  <joint name="j452" type="continuous"><parent link="l451"/><child link="l452"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l453"/>
  <joint name="j453" type="continuous"><parent link="l452"/><child link="l453"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l454"/>
  <joint name="j454" type="continuous"><parent link="l453"/><child link="l454"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l455"/>
  <joint name="j455" type="continuous"><parent link="l454"/><child link="l455"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l456"/>
  <joint name="j456" type="continuous"><parent link="l455"/><child link="l456"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l457"/>
  <joint name="j457" type="continuous"><parent link="l456"/><child link="l457"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l458"/>
  <joint name="j458" type="continuous"><parent link="l457"/><child link="l458"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l459"/>
  <joint name="j459" type="continuous"><parent link="l458"/><child link="l459"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l460"/>
  <joint name="j460" type="continuous"><parent link="l459"/><child link="l460"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l461"/>
  <joint name="j461" type="continuous"><parent link="l460"/><child link="l461"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l462"/>
  <joint name="j462" type="continuous"><parent link="l461"/><child link="l462"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l463"/>
  <joint name="j463" type="continuous"><parent link="l462"/><child link="l463"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l464"/>
  <joint name="j464" type="continuous"><parent link="l463"/><child link="l464"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l465"/>
  <joint name="j465" type="continuous"><parent link="l464"/><child link="l465"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l466"/>
  <joint name="j466" type="continuous"><parent link="l465"/><child link="l466"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l467"/>
  <joint name="j467" type="continuous"><parent link="l466"/><child link="l467"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l468"/>
  <joint name="j468" type="continuous"><parent link="l467"/><child link="l468"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l469"/>
  <joint name="j469" type="continuous"><parent link="l468"/><child link="l469"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l470"/>
  <joint name="j470" type="continuous"><parent link="l469"/><child link="l470"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l471"/>
  <joint name="j471" type="continuous"><parent link="l470"/><child link="l471"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l472"/>
  <joint name="j472" type="continuous"><parent link="l471"/><child link="l472"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l473"/>
  <joint name="j473" type="continuous"><parent link="l472"/><child link="l473"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l474"/>
  <joint name="j474" type="continuous"><parent link="l473"/><child link="l474"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l475"/>
  <joint name="j475" type="continuous"><parent link="l474"/><child link="l475"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l476"/>
  <joint name="j476" type="continuous"><parent link="l475"/><child link="l476"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l477"/>
  <joint name="j477" type="continuous"><parent link="l476"/><child link="l477"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l478"/>
  <joint name="j478" type="continuous"><parent link="l477"/><child link="l478"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l479"/>
  <joint name="j479" type="continuous"><parent link="l478"/><child link="l479"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l480"/>
  <joint name="j480" type="continuous"><parent link="l479"/><child link="l480"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l481"/>
  <joint name="j481" type="continuous"><parent link="l480"/><child link="l481"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l482"/>
  <joint name="j482" type="continuous"><parent link="l481"/><child link="l482"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l483"/>
  <joint name="j483" type="continuous"><parent link="l482"/><child link="l483"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l484"/>
  <joint name="j484" type="continuous"><parent link="l483"/><child link="l484"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l485"/>
  <joint name="j485" type="continuous"><parent link="l484"/><child link="l485"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l486"/>
  <joint name="j486" type="continuous"><parent link="l485"/><child link="l486"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l487"/>
  <joint name="j487" type="continuous"><parent link="l486"/><child link="l487"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l488"/>
  <joint name="j488" type="continuous"><parent link="l487"/><child link="l488"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l489"/>
  <joint name="j489" type="continuous"><parent link="l488"/><child link="l489"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l490"/>
  <joint name="j490" type="continuous"><parent link="l489"/><child link="l490"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l491"/>
  <joint name="j491" type="continuous"><parent link="l490"/><child link="l491"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l492"/>
  <joint name="j492" type="continuous"><parent link="l491"/><child link="l492"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l493"/>
  <joint name="j493" type="continuous"><parent link="l492"/><child link="l493"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l494"/>
  <joint name="j494" type="continuous"><parent link="l493"/><child link="l494"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l495"/>
  <joint name="j495" type="continuous"><parent link="l494"/><child link="l495"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l496"/>
  <joint name="j496" type="continuous"><parent link="l495"/><child link="l496"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l497"/>
  <joint name="j497" type="continuous"><parent link="l496"/><child link="l497"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l498"/>
  <joint name="j498" type="continuous"><parent link="l497"/><child link="l498"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l499"/>
  <joint name="j499" type="continuous"><parent link="l498"/><child link="l499"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l500"/>
  <joint name="j500" type="continuous"><parent link="l499"/><child link="l500"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l501"/>
  <joint name="j501" type="continuous"><parent link="l500"/><child link="l501"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l502"/>
  <joint name="j502" type="continuous"><parent link="l501"/><child link="l502"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l503"/>
  <joint name="j503" type="continuous"><parent link="l502"/><child link="l503"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l504"/>
  <joint name="j504" type="continuous"><parent link="l503"/><child link="l504"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l505"/>
  <joint name="j505" type="continuous"><parent link="l504"/><child link="l505"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l506"/>
  <joint name="j506" type="continuous"><parent link="l505"/><child link="l506"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l507"/>
  <joint name="j507" type="continuous"><parent link="l506"/><child link="l507"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l508"/>
  <joint name="j508" type="continuous"><parent link="l507"/><child link="l508"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l509"/>
  <joint name="j509" type="continuous"><parent link="l508"/><child link="l509"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l510"/>
  <joint name="j510" type="continuous"><parent link="l509"/><child link="l510"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l511"/>
  <joint name="j511" type="continuous"><parent link="l510"/><child link="l511"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l512"/>
  <joint name="j512" type="continuous"><parent link="l511"/><child link="l512"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l513"/>
  <joint name="j513" type="continuous"><parent link="l512"/><child link="l513"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l514"/>
  <joint name="j514" type="continuous"><parent link="l513"/><child link="l514"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l515"/>
  <joint name="j515" type="continuous"><parent link="l514"/><child link="l515"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l516"/>
  <joint name="j516" type="continuous"><parent link="l515"/><child link="l516"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l517"/>
  <joint name="j517" type="continuous"><parent link="l516"/><child link="l517"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l518"/>
  <joint name="j518" type="continuous"><parent link="l517"/><child link="l518"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l519"/>
  <joint name="j519" type="continuous"><parent link="l518"/><child link="l519"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l520"/>
  <joint name="j520" type="continuous"><parent link="l519"/><child link="l520"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l521"/>
  <joint name="j521" type="continuous"><parent link="l520"/><child link="l521"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l522"/>
  <joint name="j522" type="continuous"><parent link="l521"/><child link="l522"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l523"/>
  <joint name="j523" type="continuous"><parent link="l522"/><child link="l523"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l524"/>
  <joint name="j524" type="continuous"><parent link="l523"/><child link="l524"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l525"/>
  <joint name="j525" type="continuous"><parent link="l524"/><child link="l525"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l526"/>
  <joint name="j526" type="continuous"><parent link="l525"/><child link="l526"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l527"/>
  <joint name="j527" type="continuous"><parent link="l526"/><child link="l527"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l528"/>
  <joint name="j528" type="continuous"><parent link="l527"/><child link="l528"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l529"/>
  <joint name="j529" type="continuous"><parent link="l528"/><child link="l529"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l530"/>
  <joint name="j530" type="continuous"><parent link="l529"/><child link="l530"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l531"/>
  <joint name="j531" type="continuous"><parent link="l530"/><child link="l531"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l532"/>
  <joint name="j532" type="continuous"><parent link="l531"/><child link="l532"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l533"/>
  <joint name="j533" type="continuous"><parent link="l532"/><child link="l533"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l534"/>
  <joint name="j534" type="continuous"><parent link="l533"/><child link="l534"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l535"/>
  <joint name="j535" type="continuous"><parent link="l534"/><child link="l535"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l536"/>
  <joint name="j536" type="continuous"><parent link="l535"/><child link="l536"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l537"/>
  <joint name="j537" type="continuous"><parent link="l536"/><child link="l537"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l538"/>
  <joint name="j538" type="continuous"><parent link="l537"/><child link="l538"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l539"/>
  <joint name="j539" type="continuous"><parent link="l538"/><child link="l539"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l540"/>
  <joint name="j540" type="continuous"><parent link="l539"/><child link="l540"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l541"/>
  <joint name="j541" type="continuous"><parent link="l540"/><child link="l541"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l542"/>
  <joint name="j542" type="continuous"><parent link="l541"/><child link="l542"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l543"/>
  <joint name="j543" type="continuous"><parent link="l542"/><child link="l543"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l544"/>
  <joint name="j544" type="continuous"><parent link="l543"/><child link="l544"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l545"/>
  <joint name="j545" type="continuous"><parent link="l544"/><child link="l545"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l546"/>
  <joint name="j546" type="continuous"><parent link="l545"/><child link="l546"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l547"/>
  <joint name="j547" type="continuous"><parent link="l546"/><child link="l547"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l548"/>
  <joint name="j548" type="continuous"><parent link="l547"/><child link="l548"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l549"/>
  <joint name="j549" type="continuous"><parent link="l548"/><child link="l549"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l550"/>
  <joint name="j550" type="continuous"><parent link="l549"/><child link="l550"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l551"/>
  <joint name="j551" type="continuous"><parent link="l550"/><child link="l551"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l552"/>
  <joint name="j552" type="continuous"><parent link="l551"/><child link="l552"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l553"/>
  <joint name="j553" type="continuous"><parent link="l552"/><child link="l553"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l554"/>
  <joint name="j554" type="continuous"><parent link="l553"/><child link="l554"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l555"/>
  <joint name="j555" type="continuous"><parent link="l554"/><child link="l555"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l556"/>
  <joint name="j556" type="continuous"><parent link="l555"/><child link="l556"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l557"/>
  <joint name="j557" type="continuous"><parent link="l556"/><child link="l557"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l558"/>
  <joint name="j558" type="continuous"><parent link="l557"/><child link="l558"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l559"/>
  <joint name="j559" type="continuous"><parent link="l558"/><child link="l559"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l560"/>
  <joint name="j560" type="continuous"><parent link="l559"/><child link="l560"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l561"/>
  <joint name="j561" type="continuous"><parent link="l560"/><child link="l561"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l562"/>
  <joint name="j562" type="continuous"><parent link="l561"/><child link="l562"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l563"/>
  <joint name="j563" type="continuous"><parent link="l562"/><child link="l563"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l564"/>
  <joint name="j564" type="continuous"><parent link="l563"/><child link="l564"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l565"/>
  <joint name="j565" type="continuous"><parent link="l564"/><child link="l565"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l566"/>
  <joint name="j566" type="continuous"><parent link="l565"/><child link="l566"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l567"/>
  <joint name="j567" type="continuous"><parent link="l566"/><child link="l567"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l568"/>
  <joint name="j568" type="continuous"><parent link="l567"/><child link="l568"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l569"/>
  <joint name="j569" type="continuous"><parent link="l568"/><child link="l569"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l570"/>
  <joint name="j570" type="continuous"><parent link="l569"/><child link="l570"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l571"/>
  <joint name="j571" type="continuous"><parent link="l570"/><child link="l571"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l572"/>
  <joint name="j572" type="continuous"><parent link="l571"/><child link="l572"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l573"/>
  <joint name="j573" type="continuous"><parent link="l572"/><child link="l573"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l574"/>
  <joint name="j574" type="continuous"><parent link="l573"/><child link="l574"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l575"/>
  <joint name="j575" type="continuous"><parent link="l574"/><child link="l575"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l576"/>
  <joint name="j576" type="continuous"><parent link="l575"/><child link="l576"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l577"/>
  <joint name="j577" type="continuous"><parent link="l576"/><child link="l577"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l578"/>
  <joint name="j578" type="continuous"><parent link="l577"/><child link="l578"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l579"/>
  <joint name="j579" type="continuous"><parent link="l578"/><child link="l579"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l580"/>
  <joint name="j580" type="continuous"><parent link="l579"/><child link="l580"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l581"/>
  <joint name="j581" type="continuous"><parent link="l580"/><child link="l581"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l582"/>
  <joint name="j582" type="continuous"><parent link="l581"/><child link="l582"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l583"/>
  <joint name="j583" type="continuous"><parent link="l582"/><child link="l583"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l584"/>
  <joint name="j584" type="continuous"><parent link="l583"/><child link="l584"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l585"/>
  <joint name="j585" type="continuous"><parent link="l584"/><child link="l585"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l586"/>
  <joint name="j586" type="continuous"><parent link="l585"/><child link="l586"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l587"/>
  <joint name="j587" type="continuous"><parent link="l586"/><child link="l587"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l588"/>
  <joint name="j588" type="continuous"><parent link="l587"/><child link="l588"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l589"/>
  <joint name="j589" type="continuous"><parent link="l588"/><child link="l589"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l590"/>
  <joint name="j590" type="continuous"><parent link="l589"/><child link="l590"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l591"/>
  <joint name="j591" type="continuous"><parent link="l590"/><child link="l591"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l592"/>
  <joint name="j592" type="continuous"><parent link="l591"/><child link="l592"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l593"/>
  <joint name="j593" type="continuous"><parent link="l592"/><child link="l593"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l594"/>
  <joint name="j594" type="continuous"><parent link="l593"/><child link="l594"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l595"/>
  <joint name="j595" type="continuous"><parent link="l594"/><child link="l595"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l596"/>
  <joint name="j596" type="continuous"><parent link="l595"/><child link="l596"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l597"/>
  <joint name="j597" type="continuous"><parent link="l596"/><child link="l597"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l598"/>
  <joint name="j598" type="continuous"><parent link="l597"/><child link="l598"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l599"/>
  <joint name="j599" type="continuous"><parent link="l598"/><child link="l599"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l600"/>
  <joint name="j600" type="continuous"><parent link="l599"/><child link="l600"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l601"/>
  <joint name="j601" type="continuous"><parent link="l600"/><child link="l601"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l602"/>
  <joint name="j602" type="continuous"><parent link="l601"/><child link="l602"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l603"/>
  <joint name="j603" type="continuous"><parent link="l602"/><child link="l603"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l604"/>
  <joint name="j604" type="continuous"><parent link="l603"/><child link="l604"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l605"/>
  <joint name="j605" type="continuous"><parent link="l604"/><child link="l605"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l606"/>
  <joint name="j606" type="continuous"><parent link="l605"/><child link="l606"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l607"/>
  <joint name="j607" type="continuous"><parent link="l606"/><child link="l607"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l608"/>
  <joint name="j608" type="continuous"><parent link="l607"/><child link="l608"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l609"/>
  <joint name="j609" type="continuous"><parent link="l608"/><child link="l609"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l610"/>
  <joint name="j610" type="continuous"><parent link="l609"/><child link="l610"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l611"/>
  <joint name="j611" type="continuous"><parent link="l610"/><child link="l611"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l612"/>
  <joint name="j612" type="continuous"><parent link="l611"/><child link="l612"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l613"/>
  <joint name="j613" type="continuous"><parent link="l612"/><child link="l613"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l614"/>
  <joint name="j614" type="continuous"><parent link="l613"/><child link="l614"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l615"/>
  <joint name="j615" type="continuous"><parent link="l614"/><child link="l615"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l616"/>
  <joint name="j616" type="continuous"><parent link="l615"/><child link="l616"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l617"/>
  <joint name="j617" type="continuous"><parent link="l616"/><child link="l617"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l618"/>
  <joint name="j618" type="continuous"><parent link="l617"/><child link="l618"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l619"/>
  <joint name="j619" type="continuous"><parent link="l618"/><child link="l619"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l620"/>
  <joint name="j620" type="continuous"><parent link="l619"/><child link="l620"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l621"/>
  <joint name="j621" type="continuous"><parent link="l620"/><child link="l621"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l622"/>
  <joint name="j622" type="continuous"><parent link="l621"/><child link="l622"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l623"/>
  <joint name="j623" type="continuous"><parent link="l622"/><child link="l623"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l624"/>
  <joint name="j624" type="continuous"><parent link="l623"/><child link="l624"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l625"/>
  <joint name="j625" type="continuous"><parent link="l624"/><child link="l625"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l626"/>
  <joint name="j626" type="continuous"><parent link="l625"/><child link="l626"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l627"/>
  <joint name="j627" type="continuous"><parent link="l626"/><child link="l627"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l628"/>
  <joint name="j628" type="continuous"><parent link="l627"/><child link="l628"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l629"/>
  <joint name="j629" type="continuous"><parent link="l628"/><child link="l629"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l630"/>
  <joint name="j630" type="continuous"><parent link="l629"/><child link="l630"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l631"/>
  <joint name="j631" type="continuous"><parent link="l630"/><child link="l631"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l632"/>
  <joint name="j632" type="continuous"><parent link="l631"/><child link="l632"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l633"/>
  <joint name="j633" type="continuous"><parent link="l632"/><child link="l633"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l634"/>
  <joint name="j634" type="continuous"><parent link="l633"/><child link="l634"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l635"/>
  <joint name="j635" type="continuous"><parent link="l634"/><child link="l635"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l636"/>
  <joint name="j636" type="continuous"><parent link="l635"/><child link="l636"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l637"/>
  <joint name="j637" type="continuous"><parent link="l636"/><child link="l637"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l638"/>
  <joint name="j638" type="continuous"><parent link="l637"/><child link="l638"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l639"/>
  <joint name="j639" type="continuous"><parent link="l638"/><child link="l639"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l640"/>
  <joint name="j640" type="continuous"><parent link="l639"/><child link="l640"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l641"/>
  <joint name="j641" type="continuous"><parent link="l640"/><child link="l641"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l642"/>
  <joint name="j642" type="continuous"><parent link="l641"/><child link="l642"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l643"/>
  <joint name="j643" type="continuous"><parent link="l642"/><child link="l643"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l644"/>
  <joint name="j644" type="continuous"><parent link="l643"/><child link="l644"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l645"/>
  <joint name="j645" type="continuous"><parent link="l644"/><child link="l645"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l646"/>
  <joint name="j646" type="continuous"><parent link="l645"/><child link="l646"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l647"/>
  <joint name="j647" type="continuous"><parent link="l646"/><child link="l647"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l648"/>
  <joint name="j648" type="continuous"><parent link="l647"/><child link="l648"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l649"/>
  <joint name="j649" type="continuous"><parent link="l648"/><child link="l649"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l650"/>
  <joint name="j650" type="continuous"><parent link="l649"/><child link="l650"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l651"/>
  <joint name="j651" type="continuous"><parent link="l650"/><child link="l651"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l652"/>
  <joint name="j652" type="continuous"><parent link="l651"/><child link="l652"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l653"/>
  <joint name="j653" type="continuous"><parent link="l652"/><child link="l653"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l654"/>
  <joint name="j654" type="continuous"><parent link="l653"/><child link="l654"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l655"/>
  <joint name="j655" type="continuous"><parent link="l654"/><child link="l655"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l656"/>
  <joint name="j656" type="continuous"><parent link="l655"/><child link="l656"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l657"/>
  <joint name="j657" type="continuous"><parent link="l656"/><child link="l657"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l658"/>
  <joint name="j658" type="continuous"><parent link="l657"/><child link="l658"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l659"/>
  <joint name="j659" type="continuous"><parent link="l658"/><child link="l659"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l660"/>
  <joint name="j660" type="continuous"><parent link="l659"/><child link="l660"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l661"/>
  <joint name="j661" type="continuous"><parent link="l660"/><child link="l661"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l662"/>
  <joint name="j662" type="continuous"><parent link="l661"/><child link="l662"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l663"/>
  <joint name="j663" type="continuous"><parent link="l662"/><child link="l663"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l664"/>
  <joint name="j664" type="continuous"><parent link="l663"/><child link="l664"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l665"/>
  <joint name="j665" type="continuous"><parent link="l664"/><child link="l665"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l666"/>
  <joint name="j666" type="continuous"><parent link="l665"/><child link="l666"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l667"/>
  <joint name="j667" type="continuous"><parent link="l666"/><child link="l667"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l668"/>
  <joint name="j668" type="continuous"><parent link="l667"/><child link="l668"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l669"/>
  <joint name="j669" type="continuous"><parent link="l668"/><child link="l669"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l670"/>
  <joint name="j670" type="continuous"><parent link="l669"/><child link="l670"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l671"/>
  <joint name="j671" type="continuous"><parent link="l670"/><child link="l671"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l672"/>
  <joint name="j672" type="continuous"><parent link="l671"/><child link="l672"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l673"/>
  <joint name="j673" type="continuous"><parent link="l672"/><child link="l673"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l674"/>
  <joint name="j674" type="continuous"><parent link="l673"/><child link="l674"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l675"/>
  <joint name="j675" type="continuous"><parent link="l674"/><child link="l675"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l676"/>
  <joint name="j676" type="continuous"><parent link="l675"/><child link="l676"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l677"/>
  <joint name="j677" type="continuous"><parent link="l676"/><child link="l677"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l678"/>
  <joint name="j678" type="continuous"><parent link="l677"/><child link="l678"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l679"/>
  <joint name="j679" type="continuous"><parent link="l678"/><child link="l679"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l680"/>
  <joint name="j680" type="continuous"><parent link="l679"/><child link="l680"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l681"/>
  <joint name="j681" type="continuous"><parent link="l680"/><child link="l681"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l682"/>
  <joint name="j682" type="continuous"><parent link="l681"/><child link="l682"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l683"/>
  <joint name="j683" type="continuous"><parent link="l682"/><child link="l683"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l684"/>
  <joint name="j684" type="continuous"><parent link="l683"/><child link="l684"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l685"/>
  <joint name="j685" type="continuous"><parent link="l684"/><child link="l685"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l686"/>
  <joint name="j686" type="continuous"><parent link="l685"/><child link="l686"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l687"/>
  <joint name="j687" type="continuous"><parent link="l686"/><child link="l687"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l688"/>
  <joint name="j688" type="continuous"><parent link="l687"/><child link="l688"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l689"/>
  <joint name="j689" type="continuous"><parent link="l688"/><child link="l689"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l690"/>
  <joint name="j690" type="continuous"><parent link="l689"/><child link="l690"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l691"/>
  <joint name="j691" type="continuous"><parent link="l690"/><child link="l691"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l692"/>
  <joint name="j692" type="continuous"><parent link="l691"/><child link="l692"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l693"/>
  <joint name="j693" type="continuous"><parent link="l692"/><child link="l693"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l694"/>
  <joint name="j694" type="continuous"><parent link="l693"/><child link="l694"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l695"/>
  <joint name="j695" type="continuous"><parent link="l694"/><child link="l695"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l696"/>
  <joint name="j696" type="continuous"><parent link="l695"/><child link="l696"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l697"/>
  <joint name="j697" type="continuous"><parent link="l696"/><child link="l697"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l698"/>
  <joint name="j698" type="continuous"><parent link="l697"/><child link="l698"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l699"/>
  <joint name="j699" type="continuous"><parent link="l698"/><child link="l699"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l700"/>
  <joint name="j700" type="continuous"><parent link="l699"/><child link="l700"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l701"/>
  <joint name="j701" type="continuous"><parent link="l700"/><child link="l701"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l702"/>
  <joint name="j702" type="continuous"><parent link="l701"/><child link="l702"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l703"/>
  <joint name="j703" type="continuous"><parent link="l702"/><child link="l703"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l704"/>
  <joint name="j704" type="continuous"><parent link="l703"/><child link="l704"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l705"/>
  <joint name="j705" type="continuous"><parent link="l704"/><child link="l705"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l706"/>
  <joint name="j706" type="continuous"><parent link="l705"/><child link="l706"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l707"/>
  <joint name="j707" type="continuous"><parent link="l706"/><child link="l707"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l708"/>
  <joint name="j708" type="continuous"><parent link="l707"/><child link="l708"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l709"/>
  <joint name="j709" type="continuous"><parent link="l708"/><child link="l709"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l710"/>
  <joint name="j710" type="continuous"><parent link="l709"/><child link="l710"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l711"/>
  <joint name="j711" type="continuous"><parent link="l710"/><child link="l711"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l712"/>
  <joint name="j712" type="continuous"><parent link="l711"/><child link="l712"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l713"/>
  <joint name="j713" type="continuous"><parent link="l712"/><child link="l713"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l714"/>
  <joint name="j714" type="continuous"><parent link="l713"/><child link="l714"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l715"/>
  <joint name="j715" type="continuous"><parent link="l714"/><child link="l715"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l716"/>
  <joint name="j716" type="continuous"><parent link="l715"/><child link="l716"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l717"/>
  <joint name="j717" type="continuous"><parent link="l716"/><child link="l717"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l718"/>
  <joint name="j718" type="continuous"><parent link="l717"/><child link="l718"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l719"/>
  <joint name="j719" type="continuous"><parent link="l718"/><child link="l719"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l720"/>
  <joint name="j720" type="continuous"><parent link="l719"/><child link="l720"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l721"/>
  <joint name="j721" type="continuous"><parent link="l720"/><child link="l721"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l722"/>
  <joint name="j722" type="continuous"><parent link="l721"/><child link="l722"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l723"/>
  <joint name="j723" type="continuous"><parent link="l722"/><child link="l723"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l724"/>
  <joint name="j724" type="continuous"><parent link="l723"/><child link="l724"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l725"/>
  <joint name="j725" type="continuous"><parent link="l724"/><child link="l725"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l726"/>
  <joint name="j726" type="continuous"><parent link="l725"/><child link="l726"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l727"/>
  <joint name="j727" type="continuous"><parent link="l726"/><child link="l727"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l728"/>
  <joint name="j728" type="continuous"><parent link="l727"/><child link="l728"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l729"/>
  <joint name="j729" type="continuous"><parent link="l728"/><child link="l729"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l730"/>
  <joint name="j730" type="continuous"><parent link="l729"/><child link="l730"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l731"/>
  <joint name="j731" type="continuous"><parent link="l730"/><child link="l731"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l732"/>
  <joint name="j732" type="continuous"><parent link="l731"/><child link="l732"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l733"/>
  <joint name="j733" type="continuous"><parent link="l732"/><child link="l733"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l734"/>
  <joint name="j734" type="continuous"><parent link="l733"/><child link="l734"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l735"/>
  <joint name="j735" type="continuous"><parent link="l734"/><child link="l735"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l736"/>
  <joint name="j736" type="continuous"><parent link="l735"/><child link="l736"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l737"/>
  <joint name="j737" type="continuous"><parent link="l736"/><child link="l737"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l738"/>
  <joint name="j738" type="continuous"><parent link="l737"/><child link="l738"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l739"/>
  <joint name="j739" type="continuous"><parent link="l738"/><child link="l739"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l740"/>
  <joint name="j740" type="continuous"><parent link="l739"/><child link="l740"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l741"/>
  <joint name="j741" type="continuous"><parent link="l740"/><child link="l741"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l742"/>
  <joint name="j742" type="continuous"><parent link="l741"/><child link="l742"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l743"/>
  <joint name="j743" type="continuous"><parent link="l742"/><child link="l743"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l744"/>
  <joint name="j744" type="continuous"><parent link="l743"/><child link="l744"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l745"/>
  <joint name="j745" type="continuous"><parent link="l744"/><child link="l745"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l746"/>
  <joint name="j746" type="continuous"><parent link="l745"/><child link="l746"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l747"/>
  <joint name="j747" type="continuous"><parent link="l746"/><child link="l747"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l748"/>
  <joint name="j748" type="continuous"><parent link="l747"/><child link="l748"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l749"/>
  <joint name="j749" type="continuous"><parent link="l748"/><child link="l749"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l750"/>
  <joint name="j750" type="continuous"><parent link="l749"/><child link="l750"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l751"/>
  <joint name="j751" type="continuous"><parent link="l750"/><child link="l751"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l752"/>
  <joint name="j752" type="continuous"><parent link="l751"/><child link="l752"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l753"/>
  <joint name="j753" type="continuous"><parent link="l752"/><child link="l753"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l754"/>
  <joint name="j754" type="continuous"><parent link="l753"/><child link="l754"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l755"/>
  <joint name="j755" type="continuous"><parent link="l754"/><child link="l755"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l756"/>
  <joint name="j756" type="continuous"><parent link="l755"/><child link="l756"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l757"/>
  <joint name="j757" type="continuous"><parent link="l756"/><child link="l757"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l758"/>
  <joint name="j758" type="continuous"><parent link="l757"/><child link="l758"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l759"/>
  <joint name="j759" type="continuous"><parent link="l758"/><child link="l759"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l760"/>
  <joint name="j760" type="continuous"><parent link="l759"/><child link="l760"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l761"/>
  <joint name="j761" type="continuous"><parent link="l760"/><child link="l761"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l762"/>
  <joint name="j762" type="continuous"><parent link="l761"/><child link="l762"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l763"/>
  <joint name="j763" type="continuous"><parent link="l762"/><child link="l763"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l764"/>
  <joint name="j764" type="continuous"><parent link="l763"/><child link="l764"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l765"/>
  <joint name="j765" type="continuous"><parent link="l764"/><child link="l765"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l766"/>
  <joint name="j766" type="continuous"><parent link="l765"/><child link="l766"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l767"/>
  <joint name="j767" type="continuous"><parent link="l766"/><child link="l767"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l768"/>
  <joint name="j768" type="continuous"><parent link="l767"/><child link="l768"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l769"/>
  <joint name="j769" type="continuous"><parent link="l768"/><child link="l769"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l770"/>
  <joint name="j770" type="continuous"><parent link="l769"/><child link="l770"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l771"/>
  <joint name="j771" type="continuous"><parent link="l770"/><child link="l771"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l772"/>
  <joint name="j772" type="continuous"><parent link="l771"/><child link="l772"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l773"/>
  <joint name="j773" type="continuous"><parent link="l772"/><child link="l773"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l774"/>
  <joint name="j774" type="continuous"><parent link="l773"/><child link="l774"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l775"/>
  <joint name="j775" type="continuous"><parent link="l774"/><child link="l775"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l776"/>
  <joint name="j776" type="continuous"><parent link="l775"/><child link="l776"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l777"/>
  <joint name="j777" type="continuous"><parent link="l776"/><child link="l777"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l778"/>
  <joint name="j778" type="continuous"><parent link="l777"/><child link="l778"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l779"/>
  <joint name="j779" type="continuous"><parent link="l778"/><child link="l779"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l780"/>
  <joint name="j780" type="continuous"><parent link="l779"/><child link="l780"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l781"/>
  <joint name="j781" type="continuous"><parent link="l780"/><child link="l781"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l782"/>
  <joint name="j782" type="continuous"><parent link="l781"/><child link="l782"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l783"/>
  <joint name="j783" type="continuous"><parent link="l782"/><child link="l783"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l784"/>
  <joint name="j784" type="continuous"><parent link="l783"/><child link="l784"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l785"/>
  <joint name="j785" type="continuous"><parent link="l784"/><child link="l785"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l786"/>
  <joint name="j786" type="continuous"><parent link="l785"/><child link="l786"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l787"/>
  <joint name="j787" type="continuous"><parent link="l786"/><child link="l787"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l788"/>
  <joint name="j788" type="continuous"><parent link="l787"/><child link="l788"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l789"/>
  <joint name="j789" type="continuous"><parent link="l788"/><child link="l789"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l790"/>
  <joint name="j790" type="continuous"><parent link="l789"/><child link="l790"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l791"/>
  <joint name="j791" type="continuous"><parent link="l790"/><child link="l791"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l792"/>
  <joint name="j792" type="continuous"><parent link="l791"/><child link="l792"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l793"/>
  <joint name="j793" type="continuous"><parent link="l792"/><child link="l793"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l794"/>
  <joint name="j794" type="continuous"><parent link="l793"/><child link="l794"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l795"/>
  <joint name="j795" type="continuous"><parent link="l794"/><child link="l795"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l796"/>
  <joint name="j796" type="continuous"><parent link="l795"/><child link="l796"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l797"/>
  <joint name="j797" type="continuous"><parent link="l796"/><child link="l797"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l798"/>
  <joint name="j798" type="continuous"><parent link="l797"/><child link="l798"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l799"/>
  <joint name="j799" type="continuous"><parent link="l798"/><child link="l799"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l800"/>
  <joint name="j800" type="continuous"><parent link="l799"/><child link="l800"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l801"/>
  <joint name="j801" type="continuous"><parent link="l800"/><child link="l801"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l802"/>
  <joint name="j802" type="continuous"><parent link="l801"/><child link="l802"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l803"/>
  <joint name="j803" type="continuous"><parent link="l802"/><child link="l803"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l804"/>
  <joint name="j804" type="continuous"><parent link="l803"/><child link="l804"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l805"/>
  <joint name="j805" type="continuous"><parent link="l804"/><child link="l805"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l806"/>
  <joint name="j806" type="continuous"><parent link="l805"/><child link="l806"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l807"/>
  <joint name="j807" type="continuous"><parent link="l806"/><child link="l807"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l808"/>
  <joint name="j808" type="continuous"><parent link="l807"/><child link="l808"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l809"/>
  <joint name="j809" type="continuous"><parent link="l808"/><child link="l809"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l810"/>
  <joint name="j810" type="continuous"><parent link="l809"/><child link="l810"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l811"/>
  <joint name="j811" type="continuous"><parent link="l810"/><child link="l811"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l812"/>
  <joint name="j812" type="continuous"><parent link="l811"/><child link="l812"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l813"/>
  <joint name="j813" type="continuous"><parent link="l812"/><child link="l813"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l814"/>
  <joint name="j814" type="continuous"><parent link="l813"/><child link="l814"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l815"/>
  <joint name="j815" type="continuous"><parent link="l814"/><child link="l815"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l816"/>
  <joint name="j816" type="continuous"><parent link="l815"/><child link="l816"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l817"/>
  <joint name="j817" type="continuous"><parent link="l816"/><child link="l817"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l818"/>
  <joint name="j818" type="continuous"><parent link="l817"/><child link="l818"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l819"/>
  <joint name="j819" type="continuous"><parent link="l818"/><child link="l819"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l820"/>
  <joint name="j820" type="continuous"><parent link="l819"/><child link="l820"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l821"/>
  <joint name="j821" type="continuous"><parent link="l820"/><child link="l821"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l822"/>
  <joint name="j822" type="continuous"><parent link="l821"/><child link="l822"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l823"/>
  <joint name="j823" type="continuous"><parent link="l822"/><child link="l823"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l824"/>
  <joint name="j824" type="continuous"><parent link="l823"/><child link="l824"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l825"/>
  <joint name="j825" type="continuous"><parent link="l824"/><child link="l825"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l826"/>
  <joint name="j826" type="continuous"><parent link="l825"/><child link="l826"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l827"/>
  <joint name="j827" type="continuous"><parent link="l826"/><child link="l827"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l828"/>
  <joint name="j828" type="continuous"><parent link="l827"/><child link="l828"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l829"/>
  <joint name="j829" type="continuous"><parent link="l828"/><child link="l829"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l830"/>
  <joint name="j830" type="continuous"><parent link="l829"/><child link="l830"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l831"/>
  <joint name="j831" type="continuous"><parent link="l830"/><child link="l831"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l832"/>
  <joint name="j832" type="continuous"><parent link="l831"/><child link="l832"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l833"/>
  <joint name="j833" type="continuous"><parent link="l832"/><child link="l833"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l834"/>
  <joint name="j834" type="continuous"><parent link="l833"/><child link="l834"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l835"/>
  <joint name="j835" type="continuous"><parent link="l834"/><child link="l835"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l836"/>
  <joint name="j836" type="continuous"><parent link="l835"/><child link="l836"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l837"/>
  <joint name="j837" type="continuous"><parent link="l836"/><child link="l837"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l838"/>
  <joint name="j838" type="continuous"><parent link="l837"/><child link="l838"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l839"/>
  <joint name="j839" type="continuous"><parent link="l838"/><child link="l839"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l840"/>
  <joint name="j840" type="continuous"><parent link="l839"/><child link="l840"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l841"/>
  <joint name="j841" type="continuous"><parent link="l840"/><child link="l841"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l842"/>
  <joint name="j842" type="continuous"><parent link="l841"/><child link="l842"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l843"/>
  <joint name="j843" type="continuous"><parent link="l842"/><child link="l843"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l844"/>
  <joint name="j844" type="continuous"><parent link="l843"/><child link="l844"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l845"/>
  <joint name="j845" type="continuous"><parent link="l844"/><child link="l845"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l846"/>
  <joint name="j846" type="continuous"><parent link="l845"/><child link="l846"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l847"/>
  <joint name="j847" type="continuous"><parent link="l846"/><child link="l847"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l848"/>
  <joint name="j848" type="continuous"><parent link="l847"/><child link="l848"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l849"/>
  <joint name="j849" type="continuous"><parent link="l848"/><child link="l849"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l850"/>
  <joint name="j850" type="continuous"><parent link="l849"/><child link="l850"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l851"/>
  <joint name="j851" type="continuous"><parent link="l850"/><child link="l851"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l852"/>
  <joint name="j852" type="continuous"><parent link="l851"/><child link="l852"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l853"/>
  <joint name="j853" type="continuous"><parent link="l852"/><child link="l853"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l854"/>
  <joint name="j854" type="continuous"><parent link="l853"/><child link="l854"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l855"/>
  <joint name="j855" type="continuous"><parent link="l854"/><child link="l855"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l856"/>
  <joint name="j856" type="continuous"><parent link="l855"/><child link="l856"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l857"/>
  <joint name="j857" type="continuous"><parent link="l856"/><child link="l857"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l858"/>
  <joint name="j858" type="continuous"><parent link="l857"/><child link="l858"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l859"/>
  <joint name="j859" type="continuous"><parent link="l858"/><child link="l859"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l860"/>
  <joint name="j860" type="continuous"><parent link="l859"/><child link="l860"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l861"/>
  <joint name="j861" type="continuous"><parent link="l860"/><child link="l861"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l862"/>
  <joint name="j862" type="continuous"><parent link="l861"/><child link="l862"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l863"/>
  <joint name="j863" type="continuous"><parent link="l862"/><child link="l863"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l864"/>
  <joint name="j864" type="continuous"><parent link="l863"/><child link="l864"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l865"/>
  <joint name="j865" type="continuous"><parent link="l864"/><child link="l865"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l866"/>
  <joint name="j866" type="continuous"><parent link="l865"/><child link="l866"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l867"/>
  <joint name="j867" type="continuous"><parent link="l866"/><child link="l867"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l868"/>
  <joint name="j868" type="continuous"><parent link="l867"/><child link="l868"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l869"/>
  <joint name="j869" type="continuous"><parent link="l868"/><child link="l869"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l870"/>
  <joint name="j870" type="continuous"><parent link="l869"/><child link="l870"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l871"/>
  <joint name="j871" type="continuous"><parent link="l870"/><child link="l871"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l872"/>
  <joint name="j872" type="continuous"><parent link="l871"/><child link="l872"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l873"/>
  <joint name="j873" type="continuous"><parent link="l872"/><child link="l873"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l874"/>
  <joint name="j874" type="continuous"><parent link="l873"/><child link="l874"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l875"/>
  <joint name="j875" type="continuous"><parent link="l874"/><child link="l875"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l876"/>
  <joint name="j876" type="continuous"><parent link="l875"/><child link="l876"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l877"/>
  <joint name="j877" type="continuous"><parent link="l876"/><child link="l877"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l878"/>
  <joint name="j878" type="continuous"><parent link="l877"/><child link="l878"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l879"/>
  <joint name="j879" type="continuous"><parent link="l878"/><child link="l879"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l880"/>
  <joint name="j880" type="continuous"><parent link="l879"/><child link="l880"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l881"/>
  <joint name="j881" type="continuous"><parent link="l880"/><child link="l881"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l882"/>
  <joint name="j882" type="continuous"><parent link="l881"/><child link="l882"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l883"/>
  <joint name="j883" type="continuous"><parent link="l882"/><child link="l883"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l884"/>
  <joint name="j884" type="continuous"><parent link="l883"/><child link="l884"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l885"/>
  <joint name="j885" type="continuous"><parent link="l884"/><child link="l885"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l886"/>
  <joint name="j886" type="continuous"><parent link="l885"/><child link="l886"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l887"/>
  <joint name="j887" type="continuous"><parent link="l886"/><child link="l887"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l888"/>
  <joint name="j888" type="continuous"><parent link="l887"/><child link="l888"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l889"/>
  <joint name="j889" type="continuous"><parent link="l888"/><child link="l889"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l890"/>
  <joint name="j890" type="continuous"><parent link="l889"/><child link="l890"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l891"/>
  <joint name="j891" type="continuous"><parent link="l890"/><child link="l891"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l892"/>
  <joint name="j892" type="continuous"><parent link="l891"/><child link="l892"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l893"/>
  <joint name="j893" type="continuous"><parent link="l892"/><child link="l893"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l894"/>
  <joint name="j894" type="continuous"><parent link="l893"/><child link="l894"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l895"/>
  <joint name="j895" type="continuous"><parent link="l894"/><child link="l895"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l896"/>
  <joint name="j896" type="continuous"><parent link="l895"/><child link="l896"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l897"/>
  <joint name="j897" type="continuous"><parent link="l896"/><child link="l897"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l898"/>
  <joint name="j898" type="continuous"><parent link="l897"/><child link="l898"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l899"/>
  <joint name="j899" type="continuous"><parent link="l898"/><child link="l899"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l900"/>
  <joint name="j900" type="continuous"><parent link="l899"/><child link="l900"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l901"/>
  <joint name="j901" type="continuous"><parent link="l900"/><child link="l901"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l902"/>
  <joint name="j902" type="continuous"><parent link="l901"/><child link="l902"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l903"/>
  <joint name="j903" type="continuous"><parent link="l902"/><child link="l903"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l904"/>
  <joint name="j904" type="continuous"><parent link="l903"/><child link="l904"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l905"/>
  <joint name="j905" type="continuous"><parent link="l904"/><child link="l905"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l906"/>
  <joint name="j906" type="continuous"><parent link="l905"/><child link="l906"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l907"/>
  <joint name="j907" type="continuous"><parent link="l906"/><child link="l907"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l908"/>
  <joint name="j908" type="continuous"><parent link="l907"/><child link="l908"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l909"/>
  <joint name="j909" type="continuous"><parent link="l908"/><child link="l909"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l910"/>
  <joint name="j910" type="continuous"><parent link="l909"/><child link="l910"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l911"/>
  <joint name="j911" type="continuous"><parent link="l910"/><child link="l911"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l912"/>
  <joint name="j912" type="continuous"><parent link="l911"/><child link="l912"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l913"/>
  <joint name="j913" type="continuous"><parent link="l912"/><child link="l913"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l914"/>
  <joint name="j914" type="continuous"><parent link="l913"/><child link="l914"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l915"/>
  <joint name="j915" type="continuous"><parent link="l914"/><child link="l915"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l916"/>
  <joint name="j916" type="continuous"><parent link="l915"/><child link="l916"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l917"/>
  <joint name="j917" type="continuous"><parent link="l916"/><child link="l917"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l918"/>
  <joint name="j918" type="continuous"><parent link="l917"/><child link="l918"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l919"/>
  <joint name="j919" type="continuous"><parent link="l918"/><child link="l919"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l920"/>
  <joint name="j920" type="continuous"><parent link="l919"/><child link="l920"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l921"/>
  <joint name="j921" type="continuous"><parent link="l920"/><child link="l921"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l922"/>
  <joint name="j922" type="continuous"><parent link="l921"/><child link="l922"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l923"/>
  <joint name="j923" type="continuous"><parent link="l922"/><child link="l923"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l924"/>
  <joint name="j924" type="continuous"><parent link="l923"/><child link="l924"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l925"/>
  <joint name="j925" type="continuous"><parent link="l924"/><child link="l925"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l926"/>
  <joint name="j926" type="continuous"><parent link="l925"/><child link="l926"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l927"/>
  <joint name="j927" type="continuous"><parent link="l926"/><child link="l927"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l928"/>
  <joint name="j928" type="continuous"><parent link="l927"/><child link="l928"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l929"/>
  <joint name="j929" type="continuous"><parent link="l928"/><child link="l929"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l930"/>
  <joint name="j930" type="continuous"><parent link="l929"/><child link="l930"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l931"/>
  <joint name="j931" type="continuous"><parent link="l930"/><child link="l931"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l932"/>
  <joint name="j932" type="continuous"><parent link="l931"/><child link="l932"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l933"/>
  <joint name="j933" type="continuous"><parent link="l932"/><child link="l933"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l934"/>
  <joint name="j934" type="continuous"><parent link="l933"/><child link="l934"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l935"/>
  <joint name="j935" type="continuous"><parent link="l934"/><child link="l935"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l936"/>
  <joint name="j936" type="continuous"><parent link="l935"/><child link="l936"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l937"/>
  <joint name="j937" type="continuous"><parent link="l936"/><child link="l937"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l938"/>
  <joint name="j938" type="continuous"><parent link="l937"/><child link="l938"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l939"/>
  <joint name="j939" type="continuous"><parent link="l938"/><child link="l939"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l940"/>
  <joint name="j940" type="continuous"><parent link="l939"/><child link="l940"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l941"/>
  <joint name="j941" type="continuous"><parent link="l940"/><child link="l941"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l942"/>
  <joint name="j942" type="continuous"><parent link="l941"/><child link="l942"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l943"/>
  <joint name="j943" type="continuous"><parent link="l942"/><child link="l943"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l944"/>
  <joint name="j944" type="continuous"><parent link="l943"/><child link="l944"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l945"/>
  <joint name="j945" type="continuous"><parent link="l944"/><child link="l945"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l946"/>
  <joint name="j946" type="continuous"><parent link="l945"/><child link="l946"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l947"/>
  <joint name="j947" type="continuous"><parent link="l946"/><child link="l947"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l948"/>
  <joint name="j948" type="continuous"><parent link="l947"/><child link="l948"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l949"/>
  <joint name="j949" type="continuous"><parent link="l948"/><child link="l949"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l950"/>
  <joint name="j950" type="continuous"><parent link="l949"/><child link="l950"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l951"/>
  <joint name="j951" type="continuous"><parent link="l950"/><child link="l951"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l952"/>
  <joint name="j952" type="continuous"><parent link="l951"/><child link="l952"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l953"/>
  <joint name="j953" type="continuous"><parent link="l952"/><child link="l953"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l954"/>
  <joint name="j954" type="continuous"><parent link="l953"/><child link="l954"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l955"/>
  <joint name="j955" type="continuous"><parent link="l954"/><child link="l955"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l956"/>
  <joint name="j956" type="continuous"><parent link="l955"/><child link="l956"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l957"/>
  <joint name="j957" type="continuous"><parent link="l956"/><child link="l957"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l958"/>
  <joint name="j958" type="continuous"><parent link="l957"/><child link="l958"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l959"/>
  <joint name="j959" type="continuous"><parent link="l958"/><child link="l959"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l960"/>
  <joint name="j960" type="continuous"><parent link="l959"/><child link="l960"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l961"/>
  <joint name="j961" type="continuous"><parent link="l960"/><child link="l961"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l962"/>
  <joint name="j962" type="continuous"><parent link="l961"/><child link="l962"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l963"/>
  <joint name="j963" type="continuous"><parent link="l962"/><child link="l963"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l964"/>
  <joint name="j964" type="continuous"><parent link="l963"/><child link="l964"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l965"/>
  <joint name="j965" type="continuous"><parent link="l964"/><child link="l965"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l966"/>
  <joint name="j966" type="continuous"><parent link="l965"/><child link="l966"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l967"/>
  <joint name="j967" type="continuous"><parent link="l966"/><child link="l967"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l968"/>
  <joint name="j968" type="continuous"><parent link="l967"/><child link="l968"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l969"/>
  <joint name="j969" type="continuous"><parent link="l968"/><child link="l969"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l970"/>
  <joint name="j970" type="continuous"><parent link="l969"/><child link="l970"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l971"/>
  <joint name="j971" type="continuous"><parent link="l970"/><child link="l971"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l972"/>
  <joint name="j972" type="continuous"><parent link="l971"/><child link="l972"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l973"/>
  <joint name="j973" type="continuous"><parent link="l972"/><child link="l973"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l974"/>
  <joint name="j974" type="continuous"><parent link="l973"/><child link="l974"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l975"/>
  <joint name="j975" type="continuous"><parent link="l974"/><child link="l975"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l976"/>
  <joint name="j976" type="continuous"><parent link="l975"/><child link="l976"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l977"/>
  <joint name="j977" type="continuous"><parent link="l976"/><child link="l977"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l978"/>
  <joint name="j978" type="continuous"><parent link="l977"/><child link="l978"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l979"/>
  <joint name="j979" type="continuous"><parent link="l978"/><child link="l979"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l980"/>
  <joint name="j980" type="continuous"><parent link="l979"/><child link="l980"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l981"/>
  <joint name="j981" type="continuous"><parent link="l980"/><child link="l981"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l982"/>
  <joint name="j982" type="continuous"><parent link="l981"/><child link="l982"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l983"/>
  <joint name="j983" type="continuous"><parent link="l982"/><child link="l983"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l984"/>
  <joint name="j984" type="continuous"><parent link="l983"/><child link="l984"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l985"/>
  <joint name="j985" type="continuous"><parent link="l984"/><child link="l985"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l986"/>
  <joint name="j986" type="continuous"><parent link="l985"/><child link="l986"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l987"/>
  <joint name="j987" type="continuous"><parent link="l986"/><child link="l987"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l988"/>
  <joint name="j988" type="continuous"><parent link="l987"/><child link="l988"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l989"/>
  <joint name="j989" type="continuous"><parent link="l988"/><child link="l989"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l990"/>
  <joint name="j990" type="continuous"><parent link="l989"/><child link="l990"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l991"/>
  <joint name="j991" type="continuous"><parent link="l990"/><child link="l991"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l992"/>
  <joint name="j992" type="continuous"><parent link="l991"/><child link="l992"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l993"/>
  <joint name="j993" type="continuous"><parent link="l992"/><child link="l993"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l994"/>
  <joint name="j994" type="continuous"><parent link="l993"/><child link="l994"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l995"/>
  <joint name="j995" type="continuous"><parent link="l994"/><child link="l995"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l996"/>
  <joint name="j996" type="continuous"><parent link="l995"/><child link="l996"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l997"/>
  <joint name="j997" type="continuous"><parent link="l996"/><child link="l997"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l998"/>
  <joint name="j998" type="continuous"><parent link="l997"/><child link="l998"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l999"/>
  <joint name="j999" type="continuous"><parent link="l998"/><child link="l999"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l1000"/>
  <joint name="j1000" type="continuous"><parent link="l999"/><child link="l1000"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l1001"/>
  <joint name="j1001" type="continuous"><parent link="l1000"/><child link="l1001"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l1002"/>
  <joint name="j1002" type="continuous"><parent link="l1001"/><child link="l1002"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l1003"/>
  <joint name="j1003" type="continuous"><parent link="l1002"/><child link="l1003"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l1004"/>
  <joint name="j1004" type="continuous"><parent link="l1003"/><child link="l1004"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l1005"/>
  <joint name="j1005" type="continuous"><parent link="l1004"/><child link="l1005"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l1006"/>
  <joint name="j1006" type="continuous"><parent link="l1005"/><child link="l1006"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l1007"/>
  <joint name="j1007" type="continuous"><parent link="l1006"/><child link="l1007"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l1008"/>
  <joint name="j1008" type="continuous"><parent link="l1007"/><child link="l1008"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l1009"/>
  <joint name="j1009" type="continuous"><parent link="l1008"/><child link="l1009"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l1010"/>
  <joint name="j1010" type="continuous"><parent link="l1009"/><child link="l1010"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l1011"/>
  <joint name="j1011" type="continuous"><parent link="l1010"/><child link="l1011"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l1012"/>
  <joint name="j1012" type="continuous"><parent link="l1011"/><child link="l1012"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l1013"/>
  <joint name="j1013" type="continuous"><parent link="l1012"/><child link="l1013"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l1014"/>
  <joint name="j1014" type="continuous"><parent link="l1013"/><child link="l1014"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l1015"/>
  <joint name="j1015" type="continuous"><parent link="l1014"/><child link="l1015"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l1016"/>
  <joint name="j1016" type="continuous"><parent link="l1015"/><child link="l1016"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l1017"/>
  <joint name="j1017" type="continuous"><parent link="l1016"/><child link="l1017"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l1018"/>
  <joint name="j1018" type="continuous"><parent link="l1017"/><child link="l1018"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l1019"/>
  <joint name="j1019" type="continuous"><parent link="l1018"/><child link="l1019"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l1020"/>
  <joint name="j1020" type="continuous"><parent link="l1019"/><child link="l1020"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l1021"/>
  <joint name="j1021" type="continuous"><parent link="l1020"/><child link="l1021"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l1022"/>
  <joint name="j1022" type="continuous"><parent link="l1021"/><child link="l1022"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l1023"/>
  <joint name="j1023" type="continuous"><parent link="l1022"/><child link="l1023"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l1024"/>
  <joint name="j1024" type="continuous"><parent link="l1023"/><child link="l1024"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="l1025"/>
  <joint name="j1025" type="continuous"><parent link="l1024"/><child link="l1025"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
</robot>
