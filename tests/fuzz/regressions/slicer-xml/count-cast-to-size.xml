<?xml v¥Œ–‘ÂÝ1.0"?>
<MRML><VolumeProperty name="CT-Test" gradientOpacity="4 0 1 255 1" specularPower="10"
 scalarOpacity=" -14024 0 3071 1" specular="0.2" shade="1" imbient="0.1"
 colorTransfer="8 -1024 0 0 0 3071 1 1 1" diffusiveRange="-1024 3071"/>
</MRML>
